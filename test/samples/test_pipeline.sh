#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# ufm_pipeline end to end. test_pipeline.sh WORK DATA PART: PART "generated" runs a
# generated cloud with outliers added (always there); "scan" a real scan of DATA, exit
# 77 (skipped) when the shared data is absent. Two ctest entries, so that a machine
# without the shared data still runs and reports the generated part.
set -u
test_directory=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$1
data=$2
part=$3
mkdir -p "$work"
cd "$work" || exit 1
source "$test_directory/shell_checks.sh"
value() { sed -n "s/^$1: //p" "$2"; }

if [ "$part" = generated ]; then

# A noisy bumpy sphere plus 40 points scattered around it (fixed, so that the test
# does not depend on awk's random generator).
"$UFM_GENERATE" sphere.xyz -shape bumpy-sphere -points 5000 -noise 0.05 -seed 2 > /dev/null
check "generator exits 0" test $? -eq 0
cp sphere.xyz scan.xyz
for i in $(seq 0 39); do
  echo "$(( (i * 37) % 11 - 5 )).25 $(( (i * 53) % 13 - 6 )).5 $(( (i * 29) % 9 - 4 )).75 0 0 1"
done >> scan.xyz

"$UFM_PIPELINE" scan.xyz mesh.ply > report.txt 2> err.txt
check "pipeline exits 0" test $? -eq 0
check "report: 5040 input points" test "$(value "input points" report.txt)" = 5040
removed=$(value "outliers removed" report.txt)
check "outliers removed > 0 (got '$removed')" test "${removed:-0}" -gt 0
check "report: points = input - removed" \
  test "$(value points report.txt)" -eq $((5040 - ${removed:-0}))
check "report: watertight" grep -qx "watertight: yes" report.txt
check "report: genus 0" grep -qx "genus: 0" report.txt
check "report: no self-intersection" grep -qx "self-intersecting face pairs: 0" report.txt
check "report: smoothing off by default" grep -qx "smoothing passes: 0" report.txt
check "mesh file written" test -s mesh.ply
check "the mesh interpolates: max distance 0 from its own points" \
  test "$("$UFM_MESH_QUALITY" sphere.xyz mesh.ply | sed -n 's/^point-to-mesh distance max: //p')" = 0

"$UFM_PIPELINE" scan.xyz smooth.obj -smooth 5 > smooth.txt 2>&1
check "smoothing runs" test $? -eq 0
check "smoothing keeps the triangles" \
  test "$(value triangles smooth.txt)" = "$(value triangles report.txt)"
check "smoothing keeps it watertight" grep -qx "watertight: yes" smooth.txt
check "smoothing moves vertices off the points" \
  test "$("$UFM_MESH_QUALITY" sphere.xyz smooth.obj | sed -n 's/^point-to-mesh distance max: //p')" != 0

"$UFM_PIPELINE" scan.xyz nosor.ply -outliers none -quality 0 > nosor.txt 2>&1
check "-outliers none keeps every point" grep -qx "outliers removed: 0" nosor.txt
"$UFM_PIPELINE" scan.xyz statistical.ply -outliers statistical -quality 0 > statistical.txt 2>&1
check "-outliers statistical exits 0" test $? -eq 0
removed=$(value "outliers removed" statistical.txt)
check "-outliers statistical removes outliers (got '$removed')" test "${removed:-0}" -gt 0
check "-outliers statistical: watertight" grep -qx "watertight: yes" statistical.txt
"$UFM_PIPELINE" scan.xyz out.ply -outliers some > /dev/null 2>&1
check "bad -outliers exits 1" test $? -eq 1
"$UFM_PIPELINE" scan.xyz out.ply -density_ratio 1 > /dev/null 2>&1
check "bad -density_ratio exits 1" test $? -eq 1
"$UFM_PIPELINE" scan.xyz out.ply -sor 0 > /dev/null 2> sor.txt
check "the old -sor exits 1" test $? -eq 1
check "the old -sor names its replacement" grep -q -- "-outliers none" sor.txt
"$UFM_PIPELINE" scan.xyz out.ply -mean_k 0 > /dev/null 2>&1
check "bad -mean_k exits 1" test $? -eq 1
"$UFM_PIPELINE" missing.xyz out.ply > /dev/null 2> err.txt
check "missing input exits 1" test $? -eq 1
"$UFM_PIPELINE" -h > help.txt
check "-h documents -std_dev" grep -q "std_dev" help.txt
check "-h documents -density_ratio" grep -q "density_ratio" help.txt

echo "$failures failed"
test "$failures" -eq 0
exit
fi

scan=$data/rocker-arm/rocker-arm.obj
if [ ! -f "$scan" ]; then echo "shared data absent ($data): real scan skipped"; exit 77; fi
# A real scan through the whole pipeline: an OBJ's vertices, genus 1.
"$UFM_PIPELINE" "$scan" rocker.ply -quality 0 > rocker.txt 2>&1
check "rocker arm: exits 0" test $? -eq 0
check "rocker arm: 10044 input points" grep -qx "input points: 10044" rocker.txt
check "rocker arm: watertight" grep -qx "watertight: yes" rocker.txt
"$UFM_PIPELINE" "$scan" rocker_all.ply -outliers none -quality 0 > rocker_all.txt 2>&1
check "rocker arm without outlier removal: genus 1" grep -qx "genus: 1" rocker_all.txt
check "rocker arm without outlier removal: watertight" \
  grep -qx "watertight: yes" rocker_all.txt
echo "$failures failed"
test "$failures" -eq 0
