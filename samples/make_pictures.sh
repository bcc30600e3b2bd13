#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's pictures: a few small shared scans reconstructed and rendered, vertices
# coloured by status (grey matched by the iteration, blue closed afterwards, red open).
# Usage: bash samples/make_pictures.sh [BUILD_DIR] [DATA_DIR]  (from the checkout)
set -euo pipefail
build=${1:-build}
data=${2:-../shared/data}
out=docs/images
render=$build/samples/ufm_render
test -x "$render" || { echo "build ufm_render first ($render)"; exit 1; }
test -d "$data" || { echo "no shared data at $data"; exit 1; }
mkdir -p "$out"
picture() { # name, cloud
  "$render" "$2" "$out/$1.png" -cloud -size 480x360 -views front,side,top,iso -stats \
    | sed "s/^/$1 /"
  echo "$1 bytes: $(wc -c < "$out/$1.png")"
}
picture tum_rabbit "$data/pcl-test/tum_rabbit.xyz"
picture rocker_arm "$data/rocker-arm/rocker-arm_vertices.xyz"
picture igea_100k "$data/igea/igea_sampled_100k.xyz"
picture bunny_raw_100k "$data/stanford-bunny-raw/bunny_raw_merged_100k.xyz"
