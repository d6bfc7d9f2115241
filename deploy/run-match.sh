#!/usr/bin/env bash
# The main job: builds tiki and runs a simulated match with the whole stack (tiki-sim plus a blue and
# a yellow team, every process on DDS) inside a private network namespace. Ctrl-C stops it.
#   deploy/run-match.sh [SECONDS]     (default 120; 0 runs until Ctrl-C)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-120}
"$root/deploy/build.sh"
logs="$root/build/logs/match"
rm -f "$logs/summary.json"
"$root/deploy/netns-run.sh" "$root/build/bin/tiki-launch" "$root/deploy/stacks/match.yaml" \
  --duration "$seconds" --log_dir "$logs"
if [ -f "$logs/summary.json" ]; then
  echo "match summary ($logs/summary.json):"
  cat "$logs/summary.json"
  echo
fi
