#!/usr/bin/env bash
# Every test: builds tiki, then runs the whole suite with ctest. Tests that open sockets or DDS
# participants each run in a private network namespace of their own (deploy/netns-run.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/build.sh"
cd "$root/build"
# Without arguments, all but the long tests (label "long": a whole match, about half an hour);
# arguments go to ctest instead (`-L long`: only those, `-R NAME`: some).
[ $# -gt 0 ] || set -- -LE long
ctest --output-on-failure -j "${TIKI_TEST_JOBS:-2}" "$@"
