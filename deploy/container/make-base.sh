#!/usr/bin/env bash
# Makes the base image tiki's Containerfile starts from, localhost/tiki-debian:12: a minimal Debian
# 12 root file system from Debian's own packages (debootstrap, from the mirror apt uses), imported
# into podman. Nothing is pulled from a registry. Does nothing when the image is there.
#   deploy/container/make-base.sh [MIRROR]   (default http://deb.debian.org/debian)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
export CONTAINERS_CONF=$here/containers.conf CONTAINERS_STORAGE_CONF=$here/storage.conf
if podman image exists localhost/tiki-debian:12; then exit 0; fi
mirror=${1:-http://deb.debian.org/debian}
rootfs=$(mktemp -d /var/tmp/tiki-rootfs.XXXXXX)
trap 'rm -rf "$rootfs"' EXIT
echo "make-base: debootstrap bookworm from $mirror"
debootstrap --variant=minbase bookworm "$rootfs" "$mirror" >/dev/null
echo "deb $mirror bookworm main" > "$rootfs/etc/apt/sources.list"
tar -C "$rootfs" -c . | podman import --change 'CMD ["/bin/bash"]' - localhost/tiki-debian:12
