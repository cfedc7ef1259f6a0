#!/bin/sh
# A small --fast sweep of demo 2 with its plots (tools/plot_frames.py): sizes.png, prt.png and
# the log-log growth.png must be PNG files. The executable runs from a copy outside any tree,
# as a user's copied binary would, so it must find the tool in the source tree it was built
# from (tools/, tool_path.hpp). Usage: sweep_plots.sh AERIE SOURCE_DIR OUT_DIR
set -eu
aerie=$1 src=$2 out=$3
rm -rf "$out"
elsewhere=$(mktemp -d)
trap 'rm -rf "$elsewhere"' EXIT
cp "$aerie" "$elsewhere/aerie"
env -u AERIE_PLOT_TOOL -u AERIE_DATA_DIR "$elsewhere/aerie" sweep "$src/scenarios/thesis/demo2.epp" \
  --sizes 1,4,16 --duration 0.4 --fast --out "$out" | grep -v '^  phases'
for f in sizes prt growth; do
  magic=$(head -c 8 "$out/$f.png" | od -An -tx1 | tr -d ' \n')
  [ "$magic" = 89504e470d0a1a0a ] || { echo "$f.png is not a PNG"; exit 1; }
  echo "png: $f.png"
done
