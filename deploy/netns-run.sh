#!/usr/bin/env bash
# Runs a command inside a private network namespace that holds only `lo`, with a multicast route on
# it, so that nothing it opens (DDS, SSL multicast, simulator ports) can reach another host.
# Already inside such a namespace (TIKI_NETNS=1), it just runs the command.
set -euo pipefail
if [ "${TIKI_NETNS:-}" = "1" ]; then exec "$@"; fi
if [ "$(id -u)" -eq 0 ]; then unshare_flags=(-n); else unshare_flags=(-r -n); fi
exec unshare "${unshare_flags[@]}" -- bash -c '
  set -e
  ip link set lo up
  ip route add 224.0.0.0/4 dev lo 2>/dev/null || true
  export TIKI_NETNS=1
  exec "$@"' netns-run "$@"
