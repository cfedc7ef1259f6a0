#!/bin/sh
# The same lockstep run twice against fresh aerie-autopilot instances, each UAV on one TCP link;
# prints "same trajectory" when the two --trajectories files are identical byte for byte. The
# lockstep timeout is long: a step that stops waiting (counted in the report) breaks the
# lockstep, and a loaded CI machine can be slower than the default 0.1 s.
#   e2e_lockstep_twice.sh AERIE AUTOPILOT OUT PORT SCENARIO [AERIE ARGS...]
# The stand-ins send everything on that link (--command-link link), heartbeats too: the first
# step waits for one. INSTANCES=N runs N stand-ins (aerie-autopilot --instances N, on PORT + i)
# for demo 4's N HIL UAVs (give -D HIL_COUNT=N); each must report no lockstep timeout.
# DURATION: simulated seconds (60).
aerie=$1 autopilot=$2 out=$3 port=$4 scenario=$5
shift 5
n=${INSTANCES:-1}
# AP_LINK / SIM_LINK: other links than TCP on PORT (serial ones over pty pairs, e2e_pty.sh).
ap_link=${AP_LINK:-tcpout://127.0.0.1:$port}
sim_link=${SIM_LINK:-tcpin://127.0.0.1:$port}
here=$(dirname "$0")
# PTY_PAIRS=N: each run beside N fresh socat pty pairs (e2e_pty.sh; @PTY@ in the links).
wrap=""
[ -n "$PTY_PAIRS" ] && wrap="bash $here/e2e_pty.sh $PTY_PAIRS"
for run in a b; do
  $wrap sh "$here/e2e_standin.sh" "$aerie" "$autopilot" "${out}_$run" \
    "--link $ap_link --command-link link --instances $n" \
    --fast --duration "${DURATION:-60}" --quiet -D LOCKSTEP_TIMEOUT=5 \
    -D "HIL_LINK=\"$sim_link\"" -D 'HIL_COMMAND_LINK=""' \
    --trajectories "${out}_$run.csv" "$@" "$scenario" > "${out}_$run.log" || { cat "${out}_$run.log"; exit 1; }
  grep "PixhawkAP.*(0 timed out)" "${out}_$run.log"
  [ "$(grep -c "PixhawkAP.*(0 timed out)" "${out}_$run.log")" -eq "$n" ] || exit 1
done
cmp "${out}_a.csv" "${out}_b.csv" && echo "same trajectory"
