#!/bin/sh
# `aerie experiment` of a scenario with a DisNetIO: each run writes its summary.json with the
# "dis" section, as `aerie run --summary` does; an experiment without DisNetIO writes none.
# Usage: experiment_dis.sh AERIE SOURCE_DIR OUT_DIR
set -eu
aerie=$1 src=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
"$aerie" experiment "$src/src/aerie/disnet/test/peer.epp" -D 'DIS_GROUP="udp://239.255.42.74:3074"' \
  --seeds 1 --duration 1 --no-plots --jobs 1 --out "$out/dis" >"$out/dis.out" 2>&1
summary=$out/dis/runs/all/seed-1/summary.json
# Six UAVs: each one's first Entity State, and a Remove Entity each at the end.
python3 - "$summary" <<'PY'
import json, sys
dis = json.load(open(sys.argv[1]))["dis"][0]
print("dis section:", dis["output"])
print("first:", dis["sent"]["first"], "remove:", dis["sent"]["remove"])
PY
"$aerie" experiment "$src/scenarios/thesis/demo2.epp" -D SWARM_SIZE=2 --seeds 1 --duration 0.5 \
  --no-plots --jobs 1 --out "$out/plain" >"$out/plain.out" 2>&1
[ -f "$out/plain/runs/all/seed-1/metrics.json" ] && [ ! -e "$out/plain/runs/all/seed-1/summary.json" ] &&
  echo "no DisNetIO: no summary.json"
