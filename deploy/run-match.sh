#!/usr/bin/env bash
# The main job: builds tiki and runs a simulated match with the whole stack (tiki-sim, tiki-gc, the
# blue team on tiki-decision and the yellow team on tiki-decision-baseline, every process on DDS)
# inside a private network namespace, to the end of the match; then prints the match's table.
#   deploy/run-match.sh [HALF_SECONDS]   (default 300: Division A's two halves of 5 minutes of game
#                                         time, which the stoppages and the break make 25 minutes
#                                         or more; 60 plays two one-minute halves)
# Ctrl-C stops it early (the summary is still written).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
half=${1:-300}
if ! [[ "$half" =~ ^[0-9]+$ ]] || [ "$half" -lt 1 ]; then
  echo "usage: $0 [HALF_SECONDS]  (a whole number of seconds, default 300)" >&2
  exit 2
fi
"$root/deploy/build.sh"
logs="$root/build/logs/match"
mkdir -p "$logs"
rm -f "$logs/summary.json" "$logs/summary.txt"
# The match stack, its game controller given this half's length (and a break of at most 5 minutes).
break_s=$(( half < 300 ? (half / 6 > 10 ? half / 6 : 10) : 300 ))
"$root/deploy/netns-run.sh" "$root/build/bin/tiki-launch" "$root/deploy/stacks/match.yaml" --duration 0 \
  --log_dir "$logs" --extra_args "gc:--half_s=$half --half_time_s=$break_s"
if [ -f "$logs/summary.json" ]; then
  echo "match summary: $logs/summary.json"
  cat "$logs/summary.txt"
fi
