#!/usr/bin/env bash
# Demo 4 in real time (50 Hz frames, the HIL UAVs' flight models at 250 Hz) with K stand-in
# autopilots, with and without lockstep; prints one table row per run: P_rt, the update time,
# the HIL UAVs flying at the end, lockstep timeouts, and the CPU time of aerie and of the
# stand-in process (user + system, s).
#
#   bench/hil_lockstep_scale.sh [--bin build/bin] [--duration 20] [--link tcp|udp|serial]
#                               [--lockstep "true false"] K...
#
# tcp: one aerie-autopilot --instances K, sensors over TCP (36000 + i), commands over UDP
# (37000 + i), as PX4 SITL connects. udp: the sensors over UDP too (aerie's udpout to the
# stand-in's udpin on 36000 + i). serial: one socat pair of pseudo-terminals per UAV (socat -d -d
# pty,raw,echo=0,link=A pty,raw,echo=0,link=B), aerie on serial://.../sim<i>, the stand-in on
# serial://.../ap<i>, everything on the one link as over USB. Runs are real time: give the
# machine's load average beside the figures (printed first).
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin
duration=20
link=tcp
lockstep_values="true false"
ks=()
while [ $# -gt 0 ]; do
  case $1 in
    --bin) bin=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --link) link=$2; shift 2 ;;
    --lockstep) lockstep_values=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) ks+=("$1"); shift ;;
  esac
done
[ ${#ks[@]} -gt 0 ] || ks=(8 16 32 64)
case $link in tcp|udp|serial) ;; *) echo "--link: tcp, udp or serial" >&2; exit 2 ;; esac
if [ "$link" = serial ] && ! command -v socat > /dev/null; then
  echo "--link serial needs socat (scripts/install-deps.sh installs it)" >&2
  exit 2
fi
scenario=$here/scenarios/thesis/demo4.epp
work=$(mktemp -d "${TMPDIR:-/tmp}/aerie-hil-scale-XXXXXX")
trap 'kill $(jobs -p) 2> /dev/null; wait 2> /dev/null; rm -rf "$work"' EXIT
ticks=$(getconf CLK_TCK)

# CPU seconds (user + system) of a running process.
cpu_of() { awk -v t="$ticks" '{ printf "%.2f", ($14 + $15) / t }' "/proc/$1/stat" 2> /dev/null; }

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores; ${duration} s runs; link $link"
echo "| K | lockstep | P_rt | update ms mean / p99 | flying at the end | lockstep timeouts | aerie CPU s | autopilot CPU s |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for k in "${ks[@]}"; do
  for lockstep in $lockstep_values; do
    out=$work/k$k-$lockstep
    socats=()
    if [ "$link" = tcp ]; then
      ap_args=(--link tcpout://127.0.0.1:36000 --command-link udpout://127.0.0.1:37000)
      aerie_links=(-D 'HIL_LINK="tcpin://127.0.0.1:36000"' -D 'HIL_COMMAND_LINK="udpin://127.0.0.1:37000"')
    elif [ "$link" = udp ]; then
      ap_args=(--link udpin://127.0.0.1:36000 --command-link udpout://127.0.0.1:37000)
      aerie_links=(-D 'HIL_LINK="udpout://127.0.0.1:36000"' -D 'HIL_COMMAND_LINK="udpin://127.0.0.1:37000"')
    else
      for ((i = 0; i < k; i++)); do
        socat -d -d pty,raw,echo=0,link="$work/sim$i" pty,raw,echo=0,link="$work/ap$i" \
          2> "$out.socat$i.log" &
        socats+=($!)
      done
      for ((i = 0; i < k; i++)); do
        for _ in $(seq 100); do [ -e "$work/ap$i" ] && [ -e "$work/sim$i" ] && break; sleep 0.05; done
      done
      ap_args=(--link "serial://$work/ap0:921600" --command-link link)
      aerie_links=(-D "HIL_LINK=\"serial://$work/sim0:921600\"" -D 'HIL_COMMAND_LINK=""')
    fi
    "$bin/aerie-autopilot" --instances "$k" "${ap_args[@]}" > "$out.autopilot.log" 2>&1 &
    ap=$!
    /usr/bin/time -f "%U %S" -o "$out.time" "$bin/aerie" run "$scenario" --duration "$duration" \
      -D HIL_COUNT="$k" -D LOCKSTEP="$lockstep" "${aerie_links[@]}" > "$out.log" 2>&1
    ap_cpu=$(cpu_of $ap)
    kill $ap 2> /dev/null
    wait $ap 2> /dev/null
    for s in "${socats[@]}"; do kill "$s" 2> /dev/null; wait "$s" 2> /dev/null; done
    rm -f "$work"/sim* "$work"/ap*
    p_rt=$(sed -n 's/^P_rt \(.*\)$/\1/p' "$out.log")
    update=$(sed -n 's/^update ms: mean \([^ ]*\) .* p99 \([^ ]*\) .*/\1 \/ \2/p' "$out.log")
    flying=$(grep -c ': PixhawkAP .*: flying,' "$out.log")
    timeouts=$(sed -n 's/.* lockstep waits (\([0-9]*\) timed out).*/\1/p' "$out.log" |
      awk '{ s += $1 } END { print s + 0 }')
    aerie_cpu=$(awk 'END { printf "%.2f", $1 + $2 }' "$out.time" 2> /dev/null)
    echo "| $k | $lockstep | ${p_rt:-failed} | ${update:--} | $flying / $k | $timeouts | ${aerie_cpu:--} | ${ap_cpu:--} |"
    if [ -z "$p_rt" ]; then tail -5 "$out.log" >&2; fi
  done
done
