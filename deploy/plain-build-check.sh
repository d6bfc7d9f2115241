#!/usr/bin/env bash
# The plain CMake way works too: configures tiki with CMake's default generator (Make, where
# deploy/build.sh uses Ninja) in a fresh folder and builds the league's protocol library there.
#   deploy/plain-build-check.sh [TARGET ...]   (default target: tiki_proto)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$(mktemp -d "${TMPDIR:-/tmp}/tiki-plain-build.XXXXXX")
trap 'rm -rf "$dir"' EXIT
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(tiki_proto)
env -u CMAKE_GENERATOR cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$dir/configure.log" \
  || { cat "$dir/configure.log"; exit 1; }
grep -q '^CMAKE_GENERATOR:INTERNAL=Unix Makefiles$' "$dir/CMakeCache.txt" \
  || { echo "plain-build-check: the default generator is not Make here" >&2; exit 1; }
cmake --build "$dir" -j "${TIKI_JOBS:-$(nproc)}" --target "${targets[@]}"
echo "plain-build-check: configured with Make and built ${targets[*]}"
