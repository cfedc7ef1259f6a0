#!/bin/sh
# CLI test helper: expect_exit.sh CODE REGEX 'COMMAND' runs COMMAND with sh -c (so it may
# redirect its own output, e.g. > /dev/full) and passes when it exits with CODE and what it
# wrote to stderr matches the extended regular expression REGEX.
want=$1
regex=$2
cmd=$3
err=$(sh -c "$cmd" 2>&1 >/dev/null)
rc=$?
if [ "$rc" -ne "$want" ]; then
  printf 'exit code %s, expected %s; stderr:\n%s\n' "$rc" "$want" "$err"
  exit 1
fi
if ! printf '%s\n' "$err" | grep -Eq -- "$regex"; then
  printf 'stderr does not match "%s":\n%s\n' "$regex" "$err"
  exit 1
fi
printf 'ok: exit %s; stderr:\n%s\n' "$rc" "$err"
