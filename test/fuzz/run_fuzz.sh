#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# run_fuzz.sh FUZZER SECONDS [WORKDIR]: a bounded libFuzzer run of fuzz_reconstruct from
# a few structured seeds (written here) and the inputs of past findings
# (test/fuzz/regressions/, one file each, named for what it caught). Exits non-zero on
# a finding (crash, sanitizer report, invariant trap, an input slower than 30 s, a
# leak, more than 4 GB); the reproducer is WORKDIR/artifacts/*, to be replayed with
# `FUZZER FILE`.
set -euo pipefail
fuzzer=$1
seconds=$2
work=${3:-$(mktemp -d)}
mkdir -p "$work/corpus" "$work/seeds" "$work/artifacts"

# Seeds in decoding 1 (one byte a coordinate, values 0..15): byte 0 parameters, byte 1
# decoding, then x y z bytes.
seed() { # name flags decoding coordinates...
  local name=$1 flags=$2 decoding=$3
  shift 3
  {
    printf "\\x$(printf %02x "$flags")\\x$(printf %02x "$decoding")"
    for c in "$@"; do printf "\\x$(printf %02x "$c")"; done
  } > "$work/seeds/$name"
}
seed tetrahedron 0 1 0 0 0 1 0 0 0 1 0 0 0 1
seed cube 0 1 0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1
grid=()
for x in 0 1 2 3; do for y in 0 1 2 3; do for z in 0 1 2 3; do grid+=("$x" "$y" "$z"); done; done; done
seed grid4 0 1 "${grid[@]}"
seed grid4_paper 30 1 "${grid[@]}"
ball=()
for x in $(seq 0 15); do for y in $(seq 0 15); do for z in $(seq 0 15); do
  r=$(( (x - 8) * (x - 8) + (y - 8) * (y - 8) + (z - 8) * (z - 8) ))
  if [ "$r" -ge 30 ] && [ "$r" -le 36 ]; then ball+=("$x" "$y" "$z"); fi
done; done; done
seed ball 0 1 "${ball[@]:0:600}"
seed ball_threads 65 1 "${ball[@]:0:600}"
seed ball_open 2 1 "${ball[@]:0:600}"
seed coplanar 0 1 0 0 5 1 0 5 0 1 5 1 1 5 2 3 5 7 9 5 4 4 5
# Decoding 2 with special values (bytes 240..255).
seed specials 0 2 120 120 120 128 120 120 120 128 120 120 120 128 240 1 2 241 0 0 \
  243 120 120 245 245 245 128 128 128 250 128 128

# Past findings, fixed: run first, as seeds, so that none comes back unnoticed.
cp "$(dirname "$0")"/regressions/* "$work/seeds/"

status=0
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1} \
"$fuzzer" "$work/corpus" "$work/seeds" \
  -max_total_time="$seconds" -max_len=2402 -timeout=30 -rss_limit_mb=4096 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/" > "$work/fuzz.log" 2>&1 ||
  status=$?
grep -E '^#[0-9]+ +(pulse|DONE)|INFO: seed corpus|stat::' "$work/fuzz.log" || true
# slow-unit-* files are inputs over 10 s (reported, not findings; -timeout=30 makes a
# timeout-* finding of anything slower).
for slow in "$work/artifacts/"slow-unit-*; do
  [ -e "$slow" ] && echo "fuzz_reconstruct: slow input (not a finding): $slow"
done
if [ "$status" -ne 0 ] || ls "$work/artifacts/"{crash,leak,timeout,oom}-* > /dev/null 2>&1; then
  echo "fuzz_reconstruct: FINDING (status $status); see $work/fuzz.log and $work/artifacts"
  tail -n 60 "$work/fuzz.log"
  exit 1
fi
echo "fuzz_reconstruct: no finding in ${seconds} s"
