#!/bin/sh
# `aerie experiment` end to end: a small grid (2 values x 2 seeds of demo 2 with 8 UAVs),
#   1. run with the built-in runner, with a user metric from a plugin;
#   2. run again: every run is skipped;
#   3. interrupted after its first run finished, then resumed: the same CSVs as step 1;
#   4. the same grid as a --plan run by GNU parallel, then --collect: the same CSVs again.
# Usage: experiment.sh AERIE SOURCE_DIR OUT_DIR PLUGIN
set -eu
aerie=$1 src=$2 out=$3 plugin=$4
rm -rf "$out" && mkdir -p "$out"
grid="$src/scenarios/thesis/demo2.epp -D SWARM_SIZE=8 --vary COHESION_WEIGHT=1,4 --seeds 1-2 --duration 600 --plugin $plugin --metric MaxAltitude --no-plots"

"$aerie" experiment $grid --jobs 2 --out "$out/a" >"$out/a.out" 2>"$out/a.err"
rows=$(($(wc -l <"$out/a/runs.csv") - 1))
echo "built-in runner: $rows rows"
head -1 "$out/a/runs.csv" | tr ',' '\n' | grep -x 'max_altitude_m' >/dev/null && echo "user metric column: max_altitude_m"
# MaxAltitude saw every frame: 600 s at 50 Hz and the initial one. (600 s so that a run takes
# a good part of a second even on a fast machine: step 3's interrupt must land while runs are
# left; with 20 s all four could finish within one poll of the loop below.)
awk -F, 'NR==1{for(i=1;i<=NF;i++) if($i=="max_altitude_frames") c=i} NR>1{print "frames seen: " $c}' "$out/a/runs.csv" | sort -u

"$aerie" experiment $grid --jobs 2 --out "$out/a" 2>&1 | grep -o '4 already finished'

# Interrupt a one-at-a-time experiment once its first run has finished, then resume it.
"$aerie" experiment $grid --jobs 1 --out "$out/b" >"$out/b.out" 2>"$out/b.err" &
pid=$!
i=0
until [ "$(find "$out/b/runs" -name metrics.json 2>/dev/null | wc -l)" -ge 1 ]; do
  i=$((i + 1)); [ $i -lt 6000 ] || { echo "no run finished"; kill $pid; exit 1; }
  sleep 0.01
done
kill -INT $pid
wait $pid || true
finished=$(find "$out/b/runs" -name metrics.json | wc -l)
[ "$finished" -ge 1 ] && [ "$finished" -lt 4 ] && echo "interrupted with some runs left"
grep -o 'interrupted; [0-9] of 4 runs finished' "$out/b.err"
"$aerie" experiment $grid --jobs 1 --out "$out/b" 2>&1 | grep -o "$finished already finished"
cmp "$out/a/runs.csv" "$out/b/runs.csv" && cmp "$out/a/summary.csv" "$out/b/summary.csv" && echo "resumed: same CSVs"

# GNU parallel runs the plan; --collect gathers it.
"$aerie" experiment $grid --out "$out/c" --plan "$out/plan.txt" | grep -o 'wrote 4 runs'
parallel -j 2 <"$out/plan.txt"
"$aerie" experiment --collect "$out/c" --no-plots | grep -o '4 runs collected, 0 not finished'
cmp "$out/a/runs.csv" "$out/c/runs.csv" && cmp "$out/a/summary.csv" "$out/c/summary.csv" && echo "parallel plan: same CSVs"
