#!/usr/bin/env bash
# clang-tidy on the C++ sources changed against BASE (default: the first commit, i.e. all),
# using the release build's compile_commands.json.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
base=${TIDY_BASE:-}
if [ -n "$base" ]; then
  files=$(git diff --name-only --diff-filter=AM "$base" -- '*.cpp' | grep -v '^fuzz/' || true)
else
  files=$(git ls-files '*.cpp' | grep -v '^fuzz/' || true)
fi
[ -n "$files" ] || { echo "tidy: no changed sources"; exit 0; }
echo "$files" | xargs -r -P "$(nproc)" -n 4 clang-tidy -p build --quiet --warnings-as-errors='*' 2>/dev/null
echo "tidy: clean"
