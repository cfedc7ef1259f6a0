#!/bin/sh
# A small demo 2 run with trajectories and summary, then tools/plot_run.py on them; each picture
# must be a PNG file. Usage: plot_run.sh AERIE SOURCE_DIR OUT_DIR
set -eu
aerie=$1 src=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
"$aerie" run "$src/scenarios/thesis/demo2.epp" -D SWARM_SIZE=8 --duration 30 --fast \
  --trajectories "$out/run.csv" --summary "$out/run.json" >/dev/null
"$src/tools/plot_run.py" "$out/run.csv" "$out/run.json" -o "$out/run"
for f in tracks altitude cohesion; do
  magic=$(head -c 8 "$out/run-$f.png" | od -An -tx1 | tr -d ' \n')
  [ "$magic" = 89504e470d0a1a0a ] || { echo "run-$f.png is not a PNG"; exit 1; }
  echo "png: run-$f.png"
done
