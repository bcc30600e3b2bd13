#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The command-line tools: reports, exit codes, messages, every output format.
set -u
test_directory=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$1
mkdir -p "$work"
cd "$work" || exit 1
source "$test_directory/shell_checks.sh"

"$UFM_GENERATE" cloud.xyz -shape torus -points 4000 -seed 3 > generate.txt
check "generator exits 0" test $? -eq 0
check "generator wrote 4000 lines" test "$(wc -l < cloud.xyz)" -eq 4000

"$UFM_RECONSTRUCT" cloud.xyz mesh.ply > report.txt 2> err.txt
check "reconstruct exits 0" test $? -eq 0
for key in "points" "triangles" "matching percentage" "iterations" "unmatched points" \
           "time delaunay s" "time total s" "watertight" "genus"; do
  check "report has '$key'" grep -q "^$key: " report.txt
done
check "report: 4000 points" grep -qx "points: 4000" report.txt
check "report: watertight" grep -qx "watertight: yes" report.txt
check "report: genus 1" grep -qx "genus: 1" report.txt
check "report: 8000 triangles" grep -qx "triangles: 8000" report.txt
check "mesh file written" test -s mesh.ply

# More threads than cores: the same mesh, and nothing on stderr (TBB warns for each
# request beyond its limit). 60,000 points: the Delaunay insertion is then parallel.
"$UFM_GENERATE" large.xyz -shape sphere -points 60000 -seed 3 > /dev/null
"$UFM_RECONSTRUCT" large.xyz large_1.off -threads 1 -quality 0 -q > /dev/null 2> large_1.txt
"$UFM_RECONSTRUCT" large.xyz large_many.off -threads 64 -quality 0 -q > /dev/null \
  2> large_many.txt
check "64 threads: exits 0" test $? -eq 0
check "64 threads: the mesh of 1 thread" cmp -s large_1.off large_many.off
check "64 threads: nothing on stderr" test ! -s large_many.txt

for ext in obj vtk stl off; do
  "$UFM_RECONSTRUCT" cloud.xyz "mesh.$ext" -threads 1 > /dev/null 2>&1
  check "writes .$ext" test $? -eq 0 -a -s "mesh.$ext"
done

# Formats: ascii PLY on request, an OBJ's vertices as input, normals kept.
"$UFM_RECONSTRUCT" cloud.xyz mesh_ascii.ply -ascii -quality 0 > /dev/null 2>&1
check "-ascii writes ascii PLY" grep -qax "format ascii 1.0" mesh_ascii.ply
check "binary PLY by default" grep -qax "format binary_little_endian 1.0" mesh.ply
check "PLY keeps the input normals" grep -qax "property float nx" mesh.ply
"$UFM_RECONSTRUCT" mesh.obj from_obj.ply -quality 0 > from_obj.txt 2>&1
check "OBJ vertices as input" grep -qx "points: 4000" from_obj.txt
check "OBJ input gives the same mesh" grep -qx "triangles: 8000" from_obj.txt
printf 'VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\nPOINTS 4\nDATA ascii\n0 0 0\n1 0 0\n0 abc 0\n0 0 1\n' > words.pcd
"$UFM_RECONSTRUCT" words.pcd out.ply > /dev/null 2> err.txt
check "ascii PCD with a word is a file error" test $? -eq 1
check "ascii PCD message names the token" grep -q "'abc' is not a number" err.txt

"$UFM_RECONSTRUCT" -h > help.txt
check "-h exits 0" test $? -eq 0
check "-h documents -max_iterations" grep -q "max_iterations" help.txt

"$UFM_RECONSTRUCT" missing.xyz out.ply > /dev/null 2> err.txt
check "missing input fails" test $? -ne 0
check "missing input message" grep -q "missing.xyz" err.txt

"$UFM_RECONSTRUCT" cloud.xyz out.unknown > /dev/null 2> err.txt
check "unknown output extension fails" test $? -ne 0
check "unknown extension message" grep -q "extension" err.txt

printf '0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 3 0\n' > flat.xyz
"$UFM_RECONSTRUCT" flat.xyz out.ply > /dev/null 2> err.txt
check "coplanar cloud exits 2" test $? -eq 2
check "coplanar message" grep -q "coplanar" err.txt

printf '0 0 0\nnot a number\n' > garbage.xyz
"$UFM_RECONSTRUCT" garbage.xyz out.ply > /dev/null 2> err.txt
code=$?
check "garbage input is a file error (exit 1)" test $code -eq 1
check "garbage input message names the file" grep -q "garbage.xyz" err.txt

# Issue 32: a coordinate beyond float's range is read as NaN, counted, warned about and
# skipped like any non-finite point.
check "report: no out of range value" grep -qx "out of range values: 0" report.txt
{ cat cloud.xyz; echo "1e39 0 0 0 0 1"; } > out_of_range.xyz
"$UFM_RECONSTRUCT" out_of_range.xyz out_of_range.ply -quality 0 > out_of_range.txt \
  2> out_of_range_err.txt
check "out of range value: exits 0" test $? -eq 0
check "out of range value: counted" grep -qx "out of range values: 1" out_of_range.txt
check "out of range value: its point skipped" \
  grep -qx "skipped points: 1" out_of_range.txt
check "out of range value: the mesh of the others" \
  grep -qx "triangles: 8000" out_of_range.txt
warning="warning: out_of_range.xyz: 1 value out of float range (|v| > 3.4e38) read as"
check "out of range value: a warning" \
  grep -qxF "$warning NaN: their points are skipped" out_of_range_err.txt
"$UFM_MESH_QUALITY" out_of_range.xyz mesh.ply -fidelity 0 > out_of_range_quality.txt \
  2> out_of_range_err.txt
check "quality: out of range value, exits 0" test $? -eq 0
check "quality: out of range value, a warning" \
  grep -qxF "$warning NaN: their points count as unused input points" out_of_range_err.txt
check "quality: out of range value, one unused input point" \
  grep -qx "unused input points: 1" out_of_range_quality.txt

"$UFM_RECONSTRUCT" cloud.xyz out.ply -schedule nonsense > /dev/null 2> err.txt
check "bad option value fails" test $? -ne 0

"$UFM_RECONSTRUCT" cloud.xyz out.ply -memory_limit 1 > /dev/null 2> err.txt
check "a cloud over -memory_limit exits 2" test $? -eq 2
check "memory limit message gives the estimate" grep -q "need about .* MiB" err.txt
"$UFM_RECONSTRUCT" cloud.xyz out.ply -progress 1 > progress_out.txt 2> err.txt
check "-progress 1 runs" test $? -eq 0
# The line shows once a run has taken a second, which depends on the machine (a
# sanitizer build under load takes longer): so only its form is checked, never whether
# it shows. stderr holds nothing but "\rSTAGE NN%  T s" updates, the final newline and
# the library's own messages ("[pcl::...").
check "-progress 1 writes only progress lines to stderr" \
  test -z "$(tr '\r' '\n' < err.txt |
             grep -Ev '^$|^([a-z ]+ +[0-9]+%  +[0-9.]+ s)?(\[pcl::.*)?$')"
check "-progress 1 leaves the report alone" grep -q "^watertight: yes" progress_out.txt
"$UFM_RECONSTRUCT" cloud.xyz out.ply -progress 2 > /dev/null 2> err.txt
check "bad -progress value fails" test $? -eq 1

"$UFM_RECONSTRUCT" cloud.xyz paper.ply -paper > paper.txt 2>&1
check "-paper runs" test $? -eq 0

# ufm_mesh_quality: the figures of the mesh reconstructed above, then its errors.
"$UFM_MESH_QUALITY" cloud.xyz mesh.ply > quality.txt 2> quality_err.txt
check "mesh quality exits 0" test $? -eq 0
for key in "faces" "non-manifold edges" "non-manifold vertices" "boundary edges" \
           "boundary loops" "small boundary loops" "connected components" \
           "small components" "self-intersecting face pairs" "creased edges" \
           "unused input points" "watertight" "euler characteristic" "genus" \
           "point-to-mesh distance max" "point-to-mesh distance mean"; do
  check "quality has '$key'" grep -q "^$key: " quality.txt
done
check "quality: no self-intersecting pair" grep -qx "self-intersecting face pairs: 0" quality.txt
check "quality: no non-manifold edge" grep -qx "non-manifold edges: 0" quality.txt
check "quality: watertight" grep -qx "watertight: yes" quality.txt
check "quality: genus 1" grep -qx "genus: 1" quality.txt
check "quality: 8000 faces" grep -qx "faces: 8000" quality.txt
check "quality: every input point used" grep -qx "unused input points: 0" quality.txt
check "quality: points on the mesh" grep -qx "point-to-mesh distance max: 0" quality.txt
check "quality: measured by PMP" grep -qx "self-intersection method: polygon mesh" quality.txt
# The fidelity figures: against the points always, against a truth mesh when given.
for key in "median spacing" "points distance max spacings" \
           "points distance p99.9 spacings" "points far area share" \
           "longest edge spacings" "web triangles" "web edges" \
           "longest web edge spacings"; do
  check "quality has '$key'" grep -q "^$key: " quality.txt
done
check "quality: no web on the torus" grep -qx "web triangles: 0" quality.txt
check "quality: no far area" grep -qx "points far area share: 0" quality.txt
check "quality: nothing on stderr" test ! -s quality_err.txt
check "quality: no truth figure without a truth" \
  test "$(grep -c '^truth' quality.txt)" -eq 0
"$UFM_MESH_QUALITY" cloud.xyz mesh.ply mesh.off -samples 20000 > truth.txt 2>&1
check "quality with a truth exits 0" test $? -eq 0
for key in "truth distance max" "truth distance max at" "truth distance p99.9" \
           "truth distance mean" \
           "truth far area share" "truth to mesh distance max" \
           "truth to mesh distance mean"; do
  check "quality with a truth has '$key'" grep -q "^$key: " truth.txt
done
check "quality: the mesh on its truth" \
  awk -F': ' '/^truth (to mesh )?distance max: / { if ($2 > 1e-9) bad = 1 }
              END { exit bad }' truth.txt
check "quality: no far truth area" grep -qx "truth far area share: 0" truth.txt
"$UFM_MESH_QUALITY" cloud.xyz mesh.ply -fidelity 0 > no_fidelity.txt 2>&1
check "quality -fidelity 0: no web figure" \
  test "$(grep -c '^web\|spacing' no_fidelity.txt)" -eq 0
check "quality -fidelity 0: the quality figures" grep -qx "faces: 8000" no_fidelity.txt
"$UFM_MESH_QUALITY" cloud.xyz mesh.ply missing_truth.ply > /dev/null 2> err.txt
check "quality: missing truth exits 1" test $? -eq 1
check "quality: missing truth message" grep -q "missing_truth.ply" err.txt
"$UFM_MESH_QUALITY" cloud.xyz mesh.ply mesh.off -fidelity 0 > /dev/null 2> err.txt
check "quality: a truth with -fidelity 0 exits 1" test $? -eq 1
"$UFM_MESH_QUALITY" cloud.xyz mesh.ply -soup > quality_soup.txt 2>&1
check "quality -soup: no self-intersecting pair" \
  grep -qx "self-intersecting face pairs: 0" quality_soup.txt
"$UFM_MESH_QUALITY" cloud.xyz mesh.off > quality_off.txt 2>&1
check "quality of .off equals quality of .ply" \
  diff <(grep -v '^time' quality.txt) <(grep -v '^time' quality_off.txt)
"$UFM_MESH_QUALITY" -h > quality_help.txt
check "quality -h exits 0" test $? -eq 0
check "quality -h documents -crease_angle" grep -q "crease_angle" quality_help.txt
check "quality -h defines webs" grep -q "web edge when" quality_help.txt
"$UFM_MESH_QUALITY" cloud.xyz missing.ply > /dev/null 2> err.txt
check "quality: missing mesh exits 1" test $? -eq 1
check "quality: missing mesh message" grep -q "missing.ply" err.txt
"$UFM_MESH_QUALITY" missing.xyz mesh.ply > /dev/null 2> err.txt
check "quality: missing points exit 1" test $? -eq 1
check "quality: missing points message" grep -q "missing.xyz" err.txt
"$UFM_MESH_QUALITY" cloud.xyz mesh.ply -crease_angle 400 > /dev/null 2> err.txt
check "quality: bad option value exits 1" test $? -eq 1

# The benchmark's method runner, when built (-DPCL_UFM_BUILD_BENCHMARKS=ON): the CGAL
# peers scale_space and alpha_wrap on the torus, and a clear error (exit 1, no crash)
# on tiny and degenerate clouds.
if [ -n "${UFM_BENCH_METHOD:-}" ]; then
  for method in scale_space alpha_wrap; do
    "$UFM_BENCH_METHOD" "$method" cloud.xyz "$method.ply" > "$method.txt" \
      2> "$method.err"
    check "$method: exits 0" test $? -eq 0
    for key in "method" "points" "faces" "seconds" "cpu seconds" "peak memory mb" \
               "threads" "mesh"; do
      check "$method: report has '$key'" grep -q "^$key: " "$method.txt"
    done
    check "$method: 4000 points" grep -qx "points: 4000" "$method.txt"
    check "$method: mesh written" test -s "$method.ply"
    "$UFM_MESH_QUALITY" cloud.xyz "$method.ply" > "quality_$method.txt" 2>&1
    check "$method: quality exits 0" test $? -eq 0
    check "$method: no non-manifold edge" \
      grep -qx "non-manifold edges: 0" "quality_$method.txt"
  done
  # Interpolating: the faces are on the input points, at their input positions.
  check "scale_space: every input point used" \
    grep -qx "unused input points: 0" quality_scale_space.txt
  check "scale_space: points on the mesh" \
    grep -qx "point-to-mesh distance max: 0" quality_scale_space.txt
  check "scale_space: 4 smoothing iterations" \
    grep -qx "smoothing iterations: 4" scale_space.txt
  check "alpha_wrap: watertight" grep -qx "watertight: yes" quality_alpha_wrap.txt
  check "alpha_wrap: genus 1" grep -qx "genus: 1" quality_alpha_wrap.txt
  check "alpha_wrap: reports alpha" grep -q "^alpha: " alpha_wrap.txt

  "$UFM_BENCH_METHOD" -h > bench_help.txt
  check "bench_method -h exits 0" test $? -eq 0
  check "bench_method -h documents scale_space" grep -q "scale_space" bench_help.txt
  check "bench_method -h documents alpha_wrap's alpha" \
    grep -q "alpha 8 x the" bench_help.txt

  # Tiny and degenerate clouds.
  : > empty.xyz
  printf '0 0 0\n' > one.xyz
  for i in $(seq 20); do echo "1 2 3"; done > same.xyz
  for i in $(seq 0 49); do echo "$i $((2 * i)) $((3 * i))"; done > collinear.xyz
  for i in $(seq 20); do echo "nan nan nan"; done > nan.xyz
  printf '0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 0.5 0.5\n' > five.xyz
  for method in scale_space alpha_wrap; do
    for cloud in empty one same nan; do
      "$UFM_BENCH_METHOD" "$method" "$cloud.xyz" out.ply > /dev/null 2> err.txt
      check "$method on $cloud: exits 1" test $? -eq 1
      check "$method on $cloud: says why" grep -q "^error: " err.txt
    done
  done
  "$UFM_BENCH_METHOD" scale_space collinear.xyz out.ply > /dev/null 2> err.txt
  check "scale_space on collinear points: exits 1" test $? -eq 1
  check "scale_space on collinear points: says so" grep -q "collinear" err.txt
  "$UFM_BENCH_METHOD" scale_space five.xyz out.ply > /dev/null 2> err.txt
  check "scale_space on 5 points: exits 1" test $? -eq 1
  check "scale_space on 5 points: needs 12" grep -q "at least 12" err.txt
  # A wrap is closed around any two distinct points, collinear ones included.
  "$UFM_BENCH_METHOD" alpha_wrap collinear.xyz collinear_wrap.ply > /dev/null 2>&1
  check "alpha_wrap on collinear points: exits 0" test $? -eq 0
  "$UFM_MESH_QUALITY" collinear.xyz collinear_wrap.ply > quality_collinear.txt 2>&1
  check "alpha_wrap on collinear points: watertight" \
    grep -qx "watertight: yes" quality_collinear.txt
  # Every point twice: the spacing is that of the distinct points, and the jets see no
  # coincident neighbours.
  awk '{print; print}' cloud.xyz > doubled.xyz
  for method in scale_space alpha_wrap; do
    "$UFM_BENCH_METHOD" "$method" doubled.xyz doubled.ply > doubled.txt 2>&1
    check "$method on a doubled cloud: exits 0" test $? -eq 0
  done
fi

echo "$failures failed"
test "$failures" -eq 0
