#!/bin/sh
# Two aerie processes federated over DIS on loopback multicast: demo2 with SIZE swarming UAVs
# (default 16) and the 3 navigators, split round-robin (node 1 owns the odd-numbered half).
#   two_nodes.sh AERIE SCENARIO GROUP:PORT DURATION hold [SIZE]   both run to the end; both see
#       one swarm of SIZE UAVs in one group, its radius shrunk to under half, no UAV lost,
#       every remote player arrived once, no bad PDU; the closest pair and the near misses are
#       printed, not checked: demo2's own single-process runs pass under 10 m in about half of
#       their seeds over 5 minutes (docs/federation.md), so a bound would test the seed
#   two_nodes.sh AERIE SCENARIO GROUP:PORT DURATION restart   node 1 is killed (kill -9) at
#       6 s: its players time out at node 2 (12 s of silence), which flies on; node 1 is
#       started again at 20 s and runs to the end of node 2's run: its players come back at
#       node 2 as new arrivals (DURATION must be more than 25 s)
# The checks read each node's --summary JSON ("dis" section: docs/federation.md).
set -eu
aerie=$1 scenario=$2 group=$3 duration=$4 mode=$5 size=${6:-16}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # node, duration, log suffix
  exec "$aerie" run "$scenario" -D SWARM_SIZE="$size" -D TC_THREADS=1 --duration "$2" \
    --node "$1"/2 --dis "udp://$group" --summary "$out/n$1$3.json" >"$out/n$1$3.log" 2>&1
}
run 1 "$duration" "" & p1=$!
run 2 "$duration" "" & p2=$!
if [ "$mode" = restart ]; then
  sleep 6
  kill -9 $p1
  wait $p1 || true
  sleep 14
  run 1 $((duration - 22)) "-again" & p1=$!
fi
wait $p2 || { echo "node 2 failed:"; cat "$out/n2.log"; exit 1; }
wait $p1 || { echo "node 1 failed:"; cat "$out"/n1*.log; exit 1; }
cat "$out"/n*.log
python3 - "$out" "$mode" "$size" <<'PY'
import json, sys
out, mode, size = sys.argv[1], sys.argv[2], int(sys.argv[3])
players_total = size + 3  # the swarm and the navigators
node1_owns = (players_total + 1) // 2  # round-robin by index: node 1 takes index 0, 2, ...
remote = {1: players_total - node1_owns, 2: node1_owns}  # players the other node owns
def dis_of(name):
    s = json.load(open(f"{out}/{name}.json"))
    assert "dis" in s and len(s["dis"]) == 1, f"{name}: no dis section in the summary"
    return s, s["dis"][0]
runs = ["n2", "n1-again"] if mode == "restart" else ["n1", "n2"]
for name in runs:
    n = int(name[1])
    s, d = dis_of(name)
    r = d["received"]
    players = {p["id"]: p for p in d["remote_players"]}
    assert r["bad"] == 0, f"{name}: {r['bad']} bad PDUs"
    assert s["swarm_size"] == size, f"{name}: swarm of {s['swarm_size']}"
    assert len(players) == remote[n], f"{name}: {len(players)} remote players, want {remote[n]}"
    e = d["dead_reckoning_error_m"]
    assert e["samples"] > 0 and 0 < e["mean"] <= e["p99"] <= e["max"], f"{name}: DR error {e}"
    print(f"{name}: DR error at the next PDU mean {e['mean']:.2f} m, p99 {e['p99']:.2f} m, "
          f"max {e['max']:.2f} m ({e['samples']} PDUs)")
    if name == "n2" and mode == "restart":
        # Node 1's players: gone after the kill, back after the restart, each arrived twice.
        assert r["timed_out"] == remote[n], f"{name}: {r['timed_out']} timed out, want {remote[n]}"
        assert r["arrivals"] == 2 * remote[n], f"{name}: {r['arrivals']} arrivals"
        twice = [i for i, p in players.items() if p["arrivals"] == 2]
        assert len(twice) == remote[n], f"{name}: arrived twice: {twice}"
        print(f"{name}: the {r['timed_out']} players of the killed node timed out and came back "
              f"when it restarted ({r['arrivals']} arrivals); flew on to frame {s['frames']}")
    else:
        assert r["arrivals"] == remote[n], f"{name}: {r['arrivals']} arrivals, want {remote[n]}"
        assert all(p["arrivals"] == 1 for p in players.values())
    if mode == "hold":
        assert s["groups_end"] == 1, f"{name}: {s['groups_end']} groups at the end"
        radius = s["swarm_radius_m"]
        assert radius["end"] < 0.5 * radius["start"], f"{name}: radius {radius}"
        assert s["lost"]["count"] == 0, f"{name}: UAVs lost: {s['lost']}"
        m = s["min_separation"]
        print(f"{name}: one group, radius {radius['start']:.0f} -> {radius['end']:.0f} m, "
              f"{r['arrivals']} remote players, none lost; closest pair {m['distance_m']:.1f} m "
              f"at {m['time_s']:.1f} s, {s['near_misses']['count']} near misses (< 10 m)")
print("ok")
PY
