#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `make bench`: every benchmark of a build tree, one after the other, then the shell load, LIO flight
# and FTC benchmarks.
# Usage: Tools/bench/run_benchmarks.sh BUILD_DIR
set -eu
build=${1:?usage: run_benchmarks.sh BUILD_DIR}
for bench in "$build"/bench/bench_*; do
	[ -x "$bench" ] || continue
	echo "== $(basename "$bench")"
	if "$bench" --help 2>&1 | grep -q benchmark_filter; then
		"$bench" --benchmark_min_time=0.2   # Google Benchmark
	else
		"$bench"                             # table runner
	fi
done
echo "== shell_load (20 clients, 30 s, against an unloaded hover)"
/usr/bin/python3 "$(dirname "$0")/shell_load.py" "$build/bin" --seconds 30 --clients 20
echo "== lio_flights (the LiDAR-inertial odometry in the room and the forest)"
/usr/bin/python3 "$(dirname "$0")/lio_flights.py" "$build"
echo "== ftc_benchmark"
/usr/bin/python3 "$(dirname "$0")/ftc_benchmark.py" "$build"
