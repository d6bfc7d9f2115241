#!/usr/bin/env bash
# A picture of blue's field during a simulated match, as tiki-viewer draws it: the match stack runs
# in a private network namespace, and once play has gone on for a while headless Chromium, in the
# same namespace, takes a screenshot of http://127.0.0.1:8080/.
#   deploy/viewer-screenshot.sh [OUT.png] [SECONDS_OF_MATCH]   (defaults docs/viewer.png, 60)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(realpath -m "${1:-$root/docs/viewer.png}")
wait_s=${2:-60}
mkdir -p "$(dirname "$out")"
"$root/deploy/build.sh"
logs=$(mktemp -d)
"$root/deploy/netns-run.sh" bash -c '
  set -euo pipefail
  root=$1 out=$2 wait_s=$3 logs=$4
  "$root/build/bin/tiki-launch" "$root/deploy/stacks/match.yaml" --duration 0 --log_dir "$logs" \
    --extra_args "gc:--half_s=120 --half_time_s=10" > "$logs/launch.out" 2>&1 &
  launch=$!
  trap "kill $launch 2>/dev/null; wait $launch 2>/dev/null || true" EXIT
  # Play first: the page is drawn once the game has gone on for a while.
  sleep "$wait_s"
  profile=$(mktemp -d)
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --user-data-dir="$profile" --hide-scrollbars \
    --window-size=1440,800 --virtual-time-budget=1000 --screenshot="$out" http://127.0.0.1:8080/ 2>/dev/null
  rm -rf "$profile"
' viewer-screenshot "$root" "$out" "$wait_s" "$logs"
rm -rf "$logs"
echo "viewer: $out"
