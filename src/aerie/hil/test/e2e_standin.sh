#!/bin/sh
# End-to-end with the stand-in autopilot: starts aerie-autopilot on the given links, runs
# aerie, stops the autopilot, prints the run's output and its --summary JSON (and its
# --metrics JSON after it, when METRICS is set).
#   e2e_standin.sh AERIE AUTOPILOT OUT "AUTOPILOT ARGS" AERIE ARGS...
# The autopilot is killed (and restarted after RESTART_AFTER s) when KILL_AFTER is set.
aerie=$1 autopilot=$2 out=$3 ap_args=$4
shift 4
# shellcheck disable=SC2086
$autopilot $ap_args > "$out.autopilot.log" 2>&1 &
ap=$!
if [ -n "$KILL_AFTER" ]; then
  (sleep "$KILL_AFTER"; kill "$ap"; sleep "${RESTART_AFTER:-2}"
   $autopilot $ap_args >> "$out.autopilot.log" 2>&1 & echo $! > "$out.restarted.pid") &
fi
if [ -n "$METRICS" ]; then
  "$aerie" run "$@" --summary "$out.json" --metrics "$out.metrics.json"
else
  "$aerie" run "$@" --summary "$out.json"
fi
code=$?
kill "$ap" 2>/dev/null
[ -f "$out.restarted.pid" ] && kill "$(cat "$out.restarted.pid")" 2>/dev/null && rm -f "$out.restarted.pid"
wait 2>/dev/null
cat "$out.json"
[ -n "$METRICS" ] && cat "$out.metrics.json"
exit $code
