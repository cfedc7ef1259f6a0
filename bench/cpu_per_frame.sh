#!/usr/bin/env bash
# CPU time per frame of demo 2 as fast as possible on one TC worker, for two or more aerie
# binaries run in turns (A/B on a shared machine: CPU time, not wall time, and interleaved
# rounds, so that a busy minute hurts every binary alike). Each run's CPU time (user + system)
# minus that of a one-frame run of the same binary (the set-up: loading, trimming, placing)
# is divided by the frames; prints one line per binary and round, with the load average.
#
#   bench/cpu_per_frame.sh [--uavs 10000] [--duration 6] [--rounds 3] LABEL=BINARY[:VAR=VALUE] ...
#
# e.g. bench/cpu_per_frame.sh --uavs 1000 --duration 20 main=./aerie.main new=build/bin/aerie \
#          unstaged=build/bin/aerie:AERIE_TC_STAGED=0
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
uavs=10000
duration=6
rounds=3
while [ $# -gt 0 ]; do
  case $1 in
    --uavs) uavs=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --*) echo "cpu_per_frame.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
if [ $# -eq 0 ]; then
  echo "usage: cpu_per_frame.sh [--uavs N] [--duration S] [--rounds R] LABEL=BINARY[:VAR=VALUE] ..." >&2
  exit 2
fi
times=$(mktemp)
trap 'rm -f "$times"' EXIT

# CPU seconds (user + system) of one run of `aerie run` for `duration` seconds of flight.
cpu_seconds() {  # binary env duration
  if ! /usr/bin/time -o "$times" -f "%U %S" env $2 "$1" run "$here/scenarios/thesis/demo2.epp" \
      -D SWARM_SIZE="$uavs" -D SWARM_RADIUS_NM=3 --fast --duration "$3" --threads 1 --quiet \
      >/dev/null 2>&1; then
    echo "cpu_per_frame.sh: $1 failed (run it by hand to see why)" >&2
    exit 1
  fi
  awk '{ print $1 + $2 }' "$times"
}

echo "demo2, $uavs UAVs, --fast --threads 1, $duration s ($((${duration%.*} * 50)) frames), $rounds rounds"
for round in $(seq "$rounds"); do
  for spec in "$@"; do
    label=${spec%%=*}
    rest=${spec#*=}
    binary=${rest%%:*}
    vars=""
    [[ $rest == *:* ]] && vars=${rest#*:}
    run=$(cpu_seconds "$binary" "$vars" "$duration")
    setup=$(cpu_seconds "$binary" "$vars" 0.02)
    awk -v l="$label" -v r="$round" -v run="$run" -v setup="$setup" -v d="$duration" \
        -v load="$(cut -d' ' -f1 /proc/loadavg)" \
        'BEGIN { printf "%-10s round %d: %.3f ms CPU a frame (run %.2f s, set-up %.2f s, load %s)\n",
                 l, r, (run - setup) * 1000 / (d * 50), run, setup, load }'
  done
done
