#!/usr/bin/env bash
# tiki's container test: builds the base image (make-base.sh) and tiki's image (Containerfile),
# plays a simulated match with podman-compose (compose.yaml: one container per process) inside a
# private network namespace that holds only lo, and passes when the match reached its end with
# goals in the game controller's summary. Then it brings the match down.
#   deploy/container/test.sh [HALF_SECONDS]   (default 300: a whole match, about half an hour, after
#                                              a first image build of 20 to 30 minutes)
# The image build needs Debian's package mirror (the base image's packages); nothing else leaves
# the machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
half=${1:-300}

need=()
for p in podman podman-compose runc debootstrap; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
export CONTAINERS_CONF=$here/containers.conf CONTAINERS_STORAGE_CONF=$here/storage.conf

"$here/make-base.sh"
echo "container test: building localhost/tiki:latest"
podman build --network=host -q -f "$here/Containerfile" -t localhost/tiki:latest "$root" >/dev/null

logs=$(mktemp -d /var/tmp/tiki-container-match.XXXXXX)
echo "container test: a match of two ${half}-s halves, logs in $logs"
export TIKI_LOG_DIR=$logs TIKI_HALF_S=$half TIKI_HALF_TIME_S=10 here
"$root/deploy/netns-run.sh" bash -c '
  set -euo pipefail
  compose() {
    podman-compose --podman-path "$here/podman-host-net.sh" -f "$here/compose.yaml" -p tiki-match "$@" \
      >>"$TIKI_LOG_DIR/compose.log" 2>&1
  }
  trap "compose down -t 5 || true" EXIT
  compose up -d
  # The match over, the game controller writes its summary (a match runs about 2.5 times its halves).
  for _ in $(seq $((TIKI_HALF_S * 8 + 600))); do
    [ -s "$TIKI_LOG_DIR/summary.json" ] && break
    sleep 1
  done
  sleep 2  # the summary written out
  for c in sim blue-decision yellow-decision; do podman logs "tiki-match_${c}_1" >"$TIKI_LOG_DIR/$c.log" 2>&1 || true; done
'
summary=$logs/summary.json
[ -s "$summary" ] || { echo "container test: FAILED: no summary (see $logs)"; exit 1; }
stage=$(grep -o '^  "stage": "[A-Z_]*"' "$summary" | cut -d'"' -f4)
goals=$(grep -o '^  "goals": [0-9]*' "$summary" | grep -o '[0-9]*$')
echo "container test: the match ended in $stage with $goals goals"
[ "$stage" = POST_GAME ] && [ "${goals:-0}" -gt 0 ] || { echo "container test: FAILED (see $summary)"; exit 1; }
echo "container test: passed"
