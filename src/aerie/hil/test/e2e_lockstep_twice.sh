#!/bin/sh
# The same lockstep run twice against a fresh aerie-autopilot on one TCP link; prints "same
# trajectory" when the two --trajectories files are identical byte for byte. The lockstep
# timeout is long: a step that stops waiting (counted in the report) breaks the lockstep, and
# a loaded CI machine can be slower than the default 0.1 s.
#   e2e_lockstep_twice.sh AERIE AUTOPILOT OUT PORT SCENARIO
aerie=$1 autopilot=$2 out=$3 port=$4 scenario=$5
here=$(dirname "$0")
for run in a b; do
  sh "$here/e2e_standin.sh" "$aerie" "$autopilot" "${out}_$run" "--link tcpout://127.0.0.1:$port" \
    --fast --duration 60 --quiet -D LOCKSTEP_TIMEOUT=5 -D "HIL_LINK=\"tcpin://127.0.0.1:$port\"" -D 'HIL_COMMAND_LINK=""' \
    --trajectories "${out}_$run.csv" "$scenario" | grep "PixhawkAP.*(0 timed out)" || exit 1
done
cmp "${out}_a.csv" "${out}_b.csv" && echo "same trajectory"
