#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `make run`: boots SITL headless in a fresh working directory and runs the headline script.
# Usage: Tools/sitl/run.sh BUILD_DIR
set -eu
build=${1:?usage: run.sh BUILD_DIR}
src=$(cd "$(dirname "$0")/../.." && pwd)
workdir="$build/rootfs/run"
rm -rf "$workdir"
mkdir -p "$workdir"
RFA_SIM_SPEED=0 "$build/bin/rfa" -d -i 0 -w "$workdir" -s "$src/Tools/sitl/boot_check.rfa"
echo "working directory: $workdir"
