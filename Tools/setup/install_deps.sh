#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages rfa needs: the host build always, plus a board's cross toolchain
# when a board is named. A fast no-op when everything is present.
# Usage: Tools/setup/install_deps.sh [--check] [BOARD...]   e.g. nvidia_orinnx_default
#   --check: list what is missing and exit 1, install nothing.
set -eu

packages=(
  build-essential cmake ninja-build git
  libeigen3-dev libfastrtps-dev liboctomap-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libasan8 libubsan1 libtsan2
  clang libclang-rt-14-dev
  python3 python3-yaml python3-numpy python3-matplotlib python3-distributed python3-tqdm
)

check=0
for arg in "$@"; do
  case "$arg" in
    --check) check=1 ;;
    rfa_sitl_default) ;;
    nvidia_orinnx_default) packages+=(g++-aarch64-linux-gnu rsync) ;;
    holybro_kakuteh7_default) packages+=(gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib dfu-util) ;;
    *) echo "install_deps.sh: unknown argument '$arg'" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done

[ ${#missing[@]} -eq 0 ] && exit 0
if [ $check -eq 1 ]; then
  echo "missing packages: ${missing[*]}"
  exit 1
fi

echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
