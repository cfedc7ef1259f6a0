#!/bin/sh
# A scenario whose file name holds the byte 0xFF (not UTF-8) runs, and `run` and `sweep`
# write every output as valid JSON (the name with U+FFFD where the byte was).
#   non_utf8_name.sh AERIE SOURCE_DIR WORK_DIR
set -eu
aerie=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
name="$work/$(printf 'swarm\377.epp')"
cp "$src/scenarios/thesis/demo2.epp" "$name"
inc="$src/scenarios/thesis"
"$aerie" run -I "$inc" "$name" -D SWARM_SIZE=2 --duration 1 --fast --quiet \
  --stats "$work/stats.json" --summary "$work/summary.json"
"$aerie" sweep -I "$inc" "$name" --sizes 1,2 --duration 0.5 --fast --no-plots --summaries \
  --out "$work/sweep" >/dev/null
for f in "$work/stats.json" "$work/summary.json" "$work/sweep/stats_1.json" \
         "$work/sweep/stats_2.json" "$work/sweep/summary_1.json" "$work/sweep/summary_2.json"; do
  python3 -c 'import json, sys; json.load(open(sys.argv[1], encoding="utf-8"))' "$f"
  echo "valid JSON: $(basename "$f")"
done
python3 -c 'import json, sys; print("scenario:", ascii(json.load(open(sys.argv[1]))["scenario"]))' \
  "$work/stats.json"
