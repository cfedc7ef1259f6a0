#!/usr/bin/env bash
# Runs every libFuzzer target in the sanitizer tree (build-asan/bin, or FUZZ_BUILD_DIR) for a
# bounded time each, from its seed corpus.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
seconds=${1:-30}
dir=${FUZZ_BUILD_DIR:-build-asan}
if ! compgen -G "$dir/bin/fuzz_*" >/dev/null; then
  echo "run-fuzzers: no fuzz targets in $dir/bin (build them: make fuzz)" >&2
  exit 1
fi
status=0
for f in "$dir"/bin/fuzz_*; do
  [ -x "$f" ] || continue
  name=$(basename "$f")
  corpus_work=$(mktemp -d)
  seeds="fuzz/corpus/${name#fuzz_}"
  echo "fuzz: $name for ${seconds}s"
  if ! "$f" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      "$corpus_work" $( [ -d "$seeds" ] && echo "$seeds" ) > "$dir/$name.log" 2>&1; then
    echo "fuzz: $name FAILED, see $dir/$name.log"; tail -40 "$dir/$name.log"; status=1
  else
    grep -E 'stat::number_of_executed_units' "$dir/$name.log" || true
  fi
  rm -rf "$corpus_work"
done
exit $status
