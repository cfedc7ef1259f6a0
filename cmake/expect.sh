#!/bin/sh
# ctest helper: expect.sh CODE PATTERN COMMAND [ARGS...]
# Runs COMMAND, and passes when it exits with CODE and its output (stdout and stderr together)
# matches the extended regular expression PATTERN. ctest's own PASS_REGULAR_EXPRESSION ignores
# the exit code, which is half of what a bad-input test asserts. The output is matched as one
# line (newlines read as spaces), so a pattern can span several messages.
code=$1
pattern=$2
shift 2
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" -ne "$code" ]; then
  echo "expect.sh: exit code $rc, expected $code" >&2
  exit 1
fi
if ! printf '%s\n' "$out" | tr '\n' ' ' | grep -Eq -- "$pattern"; then
  echo "expect.sh: output does not match: $pattern" >&2
  exit 1
fi
exit 0
