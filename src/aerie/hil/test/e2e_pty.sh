#!/usr/bin/env bash
# Runs a command beside N pairs of linked pseudo-terminals, as a serial cable between aerie and
# an autopilot: socat -d -d pty,raw,echo=0,link=DIR/sim<i> pty,raw,echo=0,link=DIR/ap<i>.
# Every @PTY@ in the command's arguments becomes DIR; the pairs go when the command ends.
#   e2e_pty.sh N COMMAND [ARGS...]
n=$1
shift
command -v socat > /dev/null || { echo "e2e_pty.sh: socat is missing (scripts/install-deps.sh)"; exit 1; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/aerie-pty-XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
  wait 2> /dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
for ((i = 0; i < n; i++)); do
  socat -d -d pty,raw,echo=0,link="$dir/sim$i" pty,raw,echo=0,link="$dir/ap$i" 2> "$dir/socat$i.log" &
  pids+=($!)
done
for ((i = 0; i < n; i++)); do
  for _ in $(seq 200); do [ -e "$dir/sim$i" ] && [ -e "$dir/ap$i" ] && break; sleep 0.02; done
  [ -e "$dir/sim$i" ] || { echo "e2e_pty.sh: socat made no pty pair"; cat "$dir/socat$i.log"; exit 1; }
done
args=()
for a in "$@"; do args+=("${a//@PTY@/$dir}"); done
"${args[@]}"
