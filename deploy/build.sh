#!/usr/bin/env bash
# Installs what is missing, then configures and builds everything into build/ (binaries in build/bin).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/install-deps.sh"
jobs=${TIKI_JOBS:-$(nproc)}
if [ ! -f "$root/build/build.ninja" ]; then
  cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build "$root/build" -j "$jobs"
