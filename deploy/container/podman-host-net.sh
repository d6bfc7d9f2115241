#!/usr/bin/env bash
# podman as Debian 12's podman-compose (1.0.3) should call it: that version adds the project's
# default network (--net NAME --network-alias NAME) to a service with network_mode: host, which
# podman refuses (a known podman-compose bug). For a container on the host's network this drops
# the two; everything else passes through unchanged. test.sh gives it to podman-compose as
# --podman-path.
set -euo pipefail
host=false
prev=""
for a in "$@"; do
  if [ "$prev" = "--network" ] && [ "$a" = host ]; then host=true; fi
  prev=$a
done
if ! $host; then exec podman "$@"; fi
args=()
skip=false
for a in "$@"; do
  if $skip; then skip=false; continue; fi
  case "$a" in
    --net|--network-alias) skip=true ;;
    *) args+=("$a") ;;
  esac
done
exec podman "${args[@]}"
