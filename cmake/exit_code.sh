#!/bin/sh
# Runs a command and prints its exit code after its output, so a ctest entry can match the
# messages and the code in one PASS_REGULAR_EXPRESSION ("...error...exit code 2").
#   exit_code.sh COMMAND [ARG...]
"$@"
echo "exit code $?"
