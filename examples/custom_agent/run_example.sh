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
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
cmake -S "$here" -B "$work/plugin" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log"
cmake --build "$work/plugin" >"$work/build.log"
# Without the plugin the scenario is rejected, naming the unknown type.
if "$work/prefix/bin/aerie" check "$here/scenario.epp" >"$work/check.log" 2>&1; then
  echo "scenario accepted without the plugin"; exit 1
fi
grep -q "unknown type 'FollowNearestAgent'" "$work/check.log"
# With it, the installed aerie (and its installed aircraft) fly the followers.
AERIE_DATA_DIR="$work/prefix/share/aerie" "$work/prefix/bin/aerie" run "$here/scenario.epp" \
  --plugin "$work/plugin/libfollow_agent.so" --duration 120 --fast --summary "$work/summary.json"
