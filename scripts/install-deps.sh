#!/usr/bin/env bash
# Installs the Debian packages aerie builds and tests with. Idempotent: it runs apt only when
# something is missing, and `apt-get update` once before the first install on a new machine.
set -euo pipefail

packages=(
  cmake ninja-build g++ clang libclang-rt-14-dev clang-format clang-tidy
  libgtest-dev libgmock-dev libbenchmark-dev
  libpugixml-dev nlohmann-json3-dev libcli11-dev libboost-dev libzstd-dev zstd
  python3 python3-matplotlib parallel socat jq
  chromium
)
# Node.js and npm come with the machine; Debian's are the fallback where they do not.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The npm projects (the viewer in web/, the test-only independent peers in interop/): `npm ci`
# from the committed lock file, again only when the lock file changed since the last install.
root="$(cd "$(dirname "$0")/.." && pwd)"
for project in interop web; do
  dir="$root/$project"
  [ -f "$dir/package-lock.json" ] || continue
  stamp="$dir/node_modules/.aerie-lock.sha256"
  want="$(sha256sum "$dir/package-lock.json" | cut -d' ' -f1)"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
    continue
  fi
  echo "install-deps: npm ci in $project/"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$want" >"$stamp"
done
