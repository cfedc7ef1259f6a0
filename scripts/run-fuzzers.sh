#!/usr/bin/env bash
# Runs every libFuzzer target in build-fuzz/bin for a bounded time each, from its seed corpus.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
seconds=${1:-30}
status=0
for f in build-fuzz/bin/fuzz_*; do
  [ -x "$f" ] || continue
  name=$(basename "$f")
  corpus_work=$(mktemp -d)
  seeds="fuzz/corpus/${name#fuzz_}"
  echo "fuzz: $name for ${seconds}s"
  if ! "$f" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      "$corpus_work" $( [ -d "$seeds" ] && echo "$seeds" ) > "build-fuzz/$name.log" 2>&1; then
    echo "fuzz: $name FAILED, see build-fuzz/$name.log"; tail -40 "build-fuzz/$name.log"; status=1
  else
    grep -E 'stat::number_of_executed_units' "build-fuzz/$name.log" || true
  fi
  rm -rf "$corpus_work"
done
exit $status
