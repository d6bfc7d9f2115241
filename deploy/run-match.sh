#!/usr/bin/env bash
# The main job: builds tiki and runs a simulated match with the whole stack (tiki-sim, tiki-gc, the
# blue team on tiki-decision and the yellow team on tiki-decision-baseline, every process on DDS)
# inside a private network namespace, to the end of the match; then prints the match's table.
#   deploy/run-match.sh [HALF_SECONDS] [--realism=NAME] [--simulator=COMMAND]
#     HALF_SECONDS   default 300: Division A's two halves of 5 minutes of game time, which the
#                    stoppages and the break make 25 minutes or more; 60 plays two one-minute halves
#     --realism=NAME tiki-sim's realism profile: None (default) or Realistic (deploy/config/realism/)
#     --simulator=COMMAND  another simulator instead of tiki-sim, one that speaks the league's
#                    protocols (vision 224.5.23.2:10020, simulation control 10300, blue 10301, yellow
#                    10302), started by COMMAND inside the same namespace; tiki-gc then referees
#                    from the cameras (--truth_source=vision) and places the ball by teleport
# Ctrl-C stops it early (the summary is still written).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
half=300
realism=""
simulator=""
for arg in "$@"; do
  case "$arg" in
    --realism=*) realism=${arg#--realism=} ;;
    --simulator=*) simulator=${arg#--simulator=} ;;
    *) half=$arg ;;
  esac
done
if ! [[ "$half" =~ ^[0-9]+$ ]] || [ "$half" -lt 1 ]; then
  echo "usage: $0 [HALF_SECONDS] [--realism=NAME] [--simulator=COMMAND]  (HALF_SECONDS: a whole number, default 300)" >&2
  exit 2
fi
if [ -n "$simulator" ] && [ -n "$realism" ]; then
  echo "$0: --realism is tiki-sim's; another simulator has its own (e.g. simulator-cli --realism Realistic)" >&2
  exit 2
fi
"$root/deploy/build.sh"
logs="$root/build/logs/match"
mkdir -p "$logs"
rm -f "$logs/summary.json" "$logs/summary.txt"
# The match stack, its game controller given this half's length (and a break of at most 5 minutes).
break_s=$(( half < 300 ? (half / 6 > 10 ? half / 6 : 10) : 300 ))
extra="gc:--half_s=$half --half_time_s=$break_s"
without=""
if [ -n "$realism" ]; then extra="$extra;sim:--realism=$realism"; fi
if [ -n "$simulator" ]; then
  extra="$extra;gc:--truth_source=vision"
  without="sim"
fi
launch=("$root/build/bin/tiki-launch" "$root/deploy/stacks/match.yaml" --duration 0 --log_dir "$logs"
        --extra_args "$extra" --without="$without")
if [ -n "$simulator" ]; then
  # The simulator in the stack's namespace, its output beside the stack's logs; stopped with it.
  "$root/deploy/netns-run.sh" bash -c '
    bash -c "$1" > "$2/simulator.log" 2>&1 &
    simulator=$!
    trap "kill $simulator 2>/dev/null || true" EXIT
    shift 2
    "$@"' run-match "$simulator" "$logs" "${launch[@]}"
else
  "$root/deploy/netns-run.sh" "${launch[@]}"
fi
if [ -f "$logs/summary.json" ]; then
  echo "match summary: $logs/summary.json"
  cat "$logs/summary.txt"
fi
