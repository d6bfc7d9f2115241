#!/usr/bin/env bash
# Installs every Debian package tiki needs to build, test and run. Idempotent: when everything is
# already there it only checks (well under a second) and installs nothing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  cyclonedds-dev cyclonedds-tools
  libprotobuf-dev protobuf-compiler
  libspdlog-dev libfmt-dev libyaml-cpp-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev
  # tiki-viewer's web server, and the browser its test and screenshot run in (headless).
  libcpp-httplib-dev chromium
  iproute2 util-linux procps
  # DDS Security's certificates, governance and permissions (deploy/security/make-certs.sh).
  openssl
  # The robot firmware's cross build and its tests on an emulated Cortex-M7 (firmware/).
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev qemu-system-arm
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
