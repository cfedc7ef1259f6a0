#!/bin/sh
# Two aerie nodes in separate network namespaces joined by a veth pair, every datagram between
# them through a relay that delays it and loses some (this kernel has no netem):
#   netns.sh AERIE RELAY SCENARIO SWARM_SIZE DURATION DELAY_MS LOSS_PERCENT [TIMESTAMPS]
# (TIMESTAMPS: relative, the default, or absolute: both nodes share this machine's clock)
#
#   namespace A (10.231.0.1)                              namespace B (10.231.0.2)
#   node 1 --> 127.0.0.1:4001 relay ---- veth ----------> 10.231.0.2:4000 node 2
#   node 1 <-- 127.0.0.1:4000 relay <--- 10.231.0.1:4002 <---------------- node 2
#
# Both nodes must see the whole swarm in one group at the end (its radius shrunk to under half
# in a run of 5 minutes), no UAV lost, every remote player arrived
# (and came back if it timed out: at most 2); the relay's loss near LOSS_PERCENT; the
# dead-reckoning figures of both summaries are printed. Exits 77 (ctest: skipped) with the reason when namespaces
# cannot be made here (not root, no ip, a kernel without them).
set -eu
aerie=$1 relay=$2 scenario=$3 size=$4 duration=$5 delay=$6 loss=$7 stamps=${8:-relative}
tag=$$
a=aerie-fa-$tag b=aerie-fb-$tag
out=$(mktemp -d)
cleanup() {
  ip netns del "$a" 2>/dev/null || true
  ip netns del "$b" 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT
skip() { echo "SKIP: cannot set up network namespaces here: $1"; exit 77; }
command -v ip >/dev/null 2>&1 || skip "no ip command (iproute2)"
ip netns add "$a" 2>"$out/err" || skip "ip netns add: $(cat "$out/err")"
ip netns add "$b" 2>"$out/err" || skip "ip netns add: $(cat "$out/err")"
ip link add "va$tag" type veth peer name "vb$tag" 2>"$out/err" || skip "veth: $(cat "$out/err")"
ip link set "va$tag" netns "$a"
ip link set "vb$tag" netns "$b"
ip -n "$a" addr add 10.231.0.1/24 dev "va$tag"
ip -n "$b" addr add 10.231.0.2/24 dev "vb$tag"
for ns in "$a" "$b"; do ip -n "$ns" link set lo up; done
ip -n "$a" link set "va$tag" up
ip -n "$b" link set "vb$tag" up

ip netns exec "$a" "$relay" "$delay" "$loss" 1 $((duration + 20)) \
  127.0.0.1:4001=10.231.0.2:4000 10.231.0.1:4002=127.0.0.1:4000 >"$out/relay.log" 2>&1 &
relay_pid=$!
sleep 0.3
node() {  # name, namespace, node, output
  ip netns exec "$2" "$aerie" run "$scenario" -D SWARM_SIZE="$size" -D TC_THREADS=1 \
    --duration "$duration" --node "$3"/2 --dis "udp://$4" --dis-input udp://0.0.0.0:4000 \
    --dis-timestamps "$stamps" --summary "$out/$1.json" >"$out/$1.log" 2>&1
}
node n1 "$a" 1 127.0.0.1:4001 & p1=$!
node n2 "$b" 2 10.231.0.1:4002 & p2=$!
wait $p1 || { echo "node 1 failed:"; cat "$out/n1.log"; exit 1; }
wait $p2 || { echo "node 2 failed:"; cat "$out/n2.log"; exit 1; }
kill $relay_pid 2>/dev/null || true
wait $relay_pid 2>/dev/null || true
cat "$out/n1.log" "$out/n2.log"
cat "$out/relay.log"
python3 - "$out" "$size" "$delay" "$loss" "$duration" <<'PY'
import json, re, sys
out, size, delay, loss = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
duration = float(sys.argv[5])
got = [tuple(map(int, m)) for m in re.findall(r"(\d+) received, (\d+) forwarded, (\d+) lost",
                                               open(f"{out}/relay.log").read())]
assert len(got) == 2, f"relay: {got}"
received = sum(g[0] for g in got)
lost = sum(g[2] for g in got)
assert received > 0 and abs(100.0 * lost / received - loss) < 1.0, f"relay lost {lost} of {received}"
print(f"relay: {lost} of {received} datagrams lost ({100.0 * lost / received:.2f} %), "
      f"the rest {delay:g} ms late")
for n in (1, 2):
    s = json.load(open(f"{out}/n{n}.json"))
    d = s["dis"][0]
    r = d["received"]
    remote = len(d["remote_players"])
    assert s["swarm_size"] == size, f"node {n}: swarm of {s['swarm_size']}"
    assert r["bad"] == 0, f"node {n}: {r['bad']} bad PDUs"
    # With loss, two heartbeats lost in a row are 10 to 15 s of silence, past the 12 s
    # timeout: such a player leaves and comes back (seen once in 5 minutes of 2 % loss).
    # Every one that timed out must have come back.
    assert r["timed_out"] <= 2, f"node {n}: {r['timed_out']} remote players timed out"
    assert remote > 0 and r["arrivals"] == remote + r["timed_out"], \
        f"node {n}: {r['arrivals']} arrivals of {remote} players, {r['timed_out']} timed out"
    assert s["groups_end"] == 1, f"node {n}: {s['groups_end']} groups at the end"
    e, g = d["dead_reckoning_error_m"], d["pdu_gap_s"]
    radius = s["swarm_radius_m"]
    if duration >= 300:  # the swarm has had the time to draw together (2538 -> ~510 m)
        assert radius["end"] < 0.5 * radius["start"], f"node {n}: radius {radius}"
    assert s["lost"]["count"] == 0, f"node {n}: UAVs lost: {s['lost']}"
    print(f"node {n}: one group; {remote} remote players; DR error at the next PDU mean "
          f"{e['mean']:.2f} m, p99 {e['p99']:.2f} m, max {e['max']:.2f} m ({e['samples']} PDUs);"
          f" PDU gap mean {g['mean']:.2f} s, max {g['max']:.2f} s; min separation "
          f"{s['min_separation']['distance_m']:.1f} m; radius {radius['start']:.0f} -> "
          f"{radius['end']:.0f} m; {r['timed_out']} timed out and came back")
    if "age_at_receipt_s" in d:
        a = d["age_at_receipt_s"]
        print(f"node {n}: absolute timestamps: age at receipt mean {1000 * a['mean']:.1f} ms, "
              f"max {1000 * a['max']:.1f} ms ({a['samples']} PDUs)")
PY
