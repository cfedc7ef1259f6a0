#!/bin/sh
# Two aerie processes federated over DIS on loopback multicast: demo2 with 16 swarming UAVs
# and the 3 navigators, split round-robin (node 1: 10 players, node 2: 9).
#   two_nodes.sh AERIE SCENARIO GROUP:PORT DURATION hold   both run to the end; both see one
#       swarm of 16 UAVs in one group, no pair closer than 10 m, every remote player arrived
#   two_nodes.sh AERIE SCENARIO GROUP:PORT DURATION kill   node 1 is killed at a third of the
#       run: its players time out at node 2, which flies on to the end
set -eu
aerie=$1 scenario=$2 group=$3 duration=$4 mode=$5
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {
  exec "$aerie" run "$scenario" -D SWARM_SIZE=16 -D TC_THREADS=1 --duration "$duration" \
    --node "$1"/2 --dis "udp://$group" --summary "$out/n$1.json" >"$out/n$1.log" 2>&1
}
run 1 & p1=$!
run 2 & p2=$!
if [ "$mode" = kill ]; then
  sleep $((duration / 3))
  kill -9 $p1
  wait $p1 || true
fi
wait $p2 || { echo "node 2 failed:"; cat "$out/n2.log"; exit 1; }
[ "$mode" = kill ] || wait $p1 || { echo "node 1 failed:"; cat "$out/n1.log"; exit 1; }
cat "$out"/n*.log
python3 - "$out" "$mode" <<'PY'
import json, re, sys
out, mode = sys.argv[1], sys.argv[2]
nodes = [2] if mode == "kill" else [1, 2]
remote = {1: 9, 2: 10}  # players the other node owns
for n in nodes:
    log = open(f"{out}/n{n}.log").read()
    s = json.load(open(f"{out}/n{n}.json"))
    m = re.search(r"DIS input \S+: (\d+) datagrams, (\d+) entity states, (\d+) arrivals, "
                  r"(\d+) removed, (\d+) timed out.*; (\d+) bad", log)
    assert m, f"node {n}: no DIS input line"
    datagrams, states, arrivals, removed, timeouts, bad = map(int, m.groups())
    assert arrivals == remote[n], f"node {n}: {arrivals} arrivals, want {remote[n]}"
    assert bad == 0, f"node {n}: {bad} bad PDUs"
    assert s["swarm_size"] == 16, f"node {n}: swarm of {s['swarm_size']}"
    if mode == "kill":
        assert timeouts == remote[n], f"node {n}: {timeouts} timed out, want {remote[n]}"
        print(f"node {n}: the {timeouts} players of the killed node timed out; flew on to frame {s['frames']}")
    else:
        assert s["groups_end"] == 1, f"node {n}: {s['groups_end']} groups at the end"
        d = s["min_separation"]["distance_m"]
        assert d >= 10.0, f"node {n}: min separation {d} m"
        assert s["near_misses"]["count"] == 0
        print(f"node {n}: one group, min separation {d:.1f} m, {arrivals} remote players")
print("ok")
PY
