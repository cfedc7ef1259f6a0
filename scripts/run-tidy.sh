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
# The headers checked are this tree's own (src/aerie/*/, apps/*/), named by absolute path: the
# filter in .clang-tidy matches on any path, so it saw apps/aerie/ only in clones whose folder
# happened to be named aerie.
root=$(pwd)
filter="^$(printf '%s' "$root" | sed 's/[][\\.*^$+?(){}|]/\\&/g')/(src/aerie|apps)/"
echo "$files" | xargs -r -P "$(nproc)" -n 4 clang-tidy -p build --quiet --warnings-as-errors='*' \
  --header-filter="$filter" 2>/dev/null
echo "tidy: clean"
