#!/bin/sh
# Builds and runs the plugin example the way a user would: install aerie into a fresh
# prefix, build the plugin against it with find_package(aerie), run the example scenario
# with the installed aerie and --plugin. Used by the test flight.plugin_example.
#   run_example.sh AERIE_BUILD_DIR WORK_DIR
set -eu
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
# The code shown in docs/plugins.md is the file built here, word for word.
sed -n '/^```cpp$/,/^```$/p' "$here/../../docs/plugins.md" | sed '1d;$d' >"$work/doc_snippet.cpp"
cmp "$work/doc_snippet.cpp" "$here/follow_agent.cpp" || {
  echo "docs/plugins.md shows other code than examples/custom_agent/follow_agent.cpp"; exit 1; }
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
cmake -S "$here" -B "$work/plugin" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log"
cmake --build "$work/plugin" >"$work/build.log"
# Without the plugin the scenario is rejected, naming the unknown type.
if "$work/prefix/bin/aerie" check "$here/scenario.epp" >"$work/check.log" 2>&1; then
  echo "scenario accepted without the plugin"; exit 1
fi
grep -q "unknown type 'FollowNearestAgent'" "$work/check.log"
# With it (found by name in AERIE_PLUGIN_PATH), the installed aerie and its installed aircraft
# fly the followers.
AERIE_DATA_DIR="$work/prefix/share/aerie" AERIE_PLUGIN_PATH="$work/plugin" \
  "$work/prefix/bin/aerie" run "$here/scenario.epp" \
  --plugin follow_agent --duration 120 --fast --summary "$work/summary.json"
