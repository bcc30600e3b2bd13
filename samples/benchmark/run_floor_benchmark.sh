#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The cost of the whole reconstruction against its floor, CGAL's single-threaded 3D
# Delaunay construction, side by side in one run (issue 5): builds the benchmark tools
# (Release, -DPCL_UFM_BUILD_BENCHMARKS=ON), samples 100k, 300k and 1M points
# area-uniformly on the Igea scan mesh with Gaussian noise of 0.03% of its bounding-box
# diagonal, and runs ufm_bench_floor (2 threads, fastest of 3) on them and on the shared
# 100k samples of Igea (clean) and the raw bunny. Without the shared data folder it
# uses the generated pebble at the same sizes (noise 10% of the spacing).
#
# Usage: bash samples/benchmark/run_floor_benchmark.sh [-build DIR] [-data DIR]
#                                                      [-repeat N] [-threads N]
# Writes DIR/floor_results/floor.md (the table) and floor.txt (every figure).
#
# Instruction profile of one stage mix (repeatable on a shared machine), for example:
#   valgrind --tool=callgrind --callgrind-out-file=ufm.callgrind \
#     DIR/samples/ufm_reconstruct CLOUD out.ply -threads 1 -quality 0 -q
#   callgrind_annotate --inclusive=yes ufm.callgrind | grep pcl_ufm:: | head -30
set -euo pipefail

script_directory=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_directory=$(cd "$script_directory/../.." && pwd)
build_directory="$source_directory/build-benchmark"
data_directory="$source_directory/../shared/data"
repeat=3
threads=2
while [ $# -gt 0 ]; do
  case "$1" in
    -build) build_directory=$2; shift 2 ;;
    -data) data_directory=$2; shift 2 ;;
    -repeat) repeat=$2; shift 2 ;;
    -threads) threads=$2; shift 2 ;;
    -h|--help) sed -n '3,20p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "error: unknown argument $1 (see -h)" >&2; exit 1 ;;
  esac
done

cmake -S "$source_directory" -B "$build_directory" -DCMAKE_BUILD_TYPE=Release \
  -DPCL_UFM_BUILD_BENCHMARKS=ON
cmake --build "$build_directory" -j2 --target ufm_bench_floor ufm_bench_sample \
  ufm_generate_cloud
results="$build_directory/floor_results"
mkdir -p "$results"
clouds=()
if [ -f "$data_directory/igea/igea.ply" ]; then
  for size in 100000 300000 1000000; do
    "$build_directory/samples/benchmark/ufm_bench_sample" surface \
      "$data_directory/igea/igea.ply" "$size" "$results/igea_noisy_$size.xyz" \
      -noise_diagonal 0.0003 -seed 1 > /dev/null
    clouds+=("$results/igea_noisy_$size.xyz")
  done
  clouds+=("$data_directory/igea/igea_sampled_100k.xyz"
           "$data_directory/stanford-bunny-raw/bunny_raw_merged_100k.xyz")
else
  echo "no shared data at $data_directory: generated pebbles instead" >&2
  for size in 100000 300000 1000000; do
    "$build_directory/samples/ufm_generate_cloud" "$results/pebble_$size.xyz" \
      -points "$size" -noise 0.1 > /dev/null
    clouds+=("$results/pebble_$size.xyz")
  done
fi
"$build_directory/samples/benchmark/ufm_bench_floor" -threads "$threads" \
  -repeat "$repeat" "${clouds[@]}" | tee "$results/floor.txt"
grep '^|' "$results/floor.txt" > "$results/floor.md"
echo "table: $results/floor.md"
