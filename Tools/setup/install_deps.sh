#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every Debian 12 package rfa needs. A fast no-op when all are present.
# Usage: Tools/setup/install_deps.sh [--check]   (--check: exit 1 if something is missing, install nothing)
set -eu

packages=(
  build-essential cmake ninja-build git
  libeigen3-dev libfastrtps-dev liboctomap-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libasan8 libubsan1 libtsan2
  python3 python3-yaml python3-numpy python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done

[ ${#missing[@]} -eq 0 ] && exit 0
if [ "${1:-}" = "--check" ]; then
  echo "missing packages: ${missing[*]}"
  exit 1
fi

echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
