#!/bin/sh
# Runs AERIE SCENARIO (a DIS output to 127.0.0.1) in a network namespace of its own, where
# loopback is down and every send fails, and checks that the drops count the PDUs of the
# unsent datagrams, not the datagrams: unreachable.sh AERIE SCENARIO PDUS DATAGRAMS.
# Exits 77 (ctest: skipped) with the reason where no namespace can be made (not root).
set -u
aerie=$1 scenario=$2 pdus=$3 datagrams=$4
if ! err=$(unshare -n true 2>&1); then
  echo "SKIP: cannot make a network namespace here (unshare -n): $err"
  exit 77
fi
out=$(unshare -n "$aerie" run "$scenario" --fast --duration 1 2>&1)
code=$?
echo "$out"
fail() { echo "FAIL: $1"; exit 1; }
[ "$code" -eq 1 ] || fail "exit code $code, expected 1 (nothing could be sent)"
echo "$out" | grep -q "Network is unreachable" || fail "no 'Network is unreachable' reason"
echo "$out" | grep -q "$pdus PDUs in $datagrams datagrams, .* $pdus send drops" ||
  fail "expected $pdus PDUs in $datagrams datagrams and $pdus send drops"
echo "PASS: $pdus PDUs in $datagrams unsent datagrams counted as $pdus drops"
