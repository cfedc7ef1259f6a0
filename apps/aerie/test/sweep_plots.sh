#!/bin/sh
# A small --fast sweep of demo 2 with its plots (tools/plot_frames.py): sizes.png, prt.png and
# the log-log growth.png must be PNG files. Usage: sweep_plots.sh AERIE SOURCE_DIR OUT_DIR
set -eu
aerie=$1 src=$2 out=$3
rm -rf "$out"
AERIE_PLOT_TOOL="$src/tools/plot_frames.py" "$aerie" sweep "$src/scenarios/thesis/demo2.epp" \
  --sizes 1,4,16 --duration 0.4 --fast --out "$out" | grep -v '^  phases'
for f in sizes prt growth; do
  magic=$(head -c 8 "$out/$f.png" | od -An -tx1 | tr -d ' \n')
  [ "$magic" = 89504e470d0a1a0a ] || { echo "$f.png is not a PNG"; exit 1; }
  echo "png: $f.png"
done
