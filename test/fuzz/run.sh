#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every fuzz target of BUILD_DIR/fuzz for a bounded time, each from a fresh copy of its seed
# corpus in test/fuzz/NAME/ (the repository's corpus is never written). Any crash, leak, timeout,
# memory blow-up or failed property fails the run and prints the reproducer.
# Usage: test/fuzz/run.sh BUILD_DIR [SECONDS_PER_TARGET]
set -u

build=$(cd "$1" && pwd)
seconds=${2:-10}
source_dir=$(cd "$(dirname "$0")" && pwd)
work="$build/fuzz/run"
failed=0

rm -rf "$work"
# The targets that write files do so on every input: in memory that is a hundred times faster.
TMPDIR=$(mktemp -d /dev/shm/rfa-fuzz.XXXXXX 2>/dev/null || mktemp -d)
export TMPDIR
trap 'rm -rf "$TMPDIR"' EXIT
for target in "$build"/fuzz/fuzz_*; do
  name=${target##*/fuzz_}
  mkdir -p "$work/$name/corpus" "$work/$name/artifacts"
  cp "$source_dir/$name"/* "$work/$name/corpus/"
  # -timeout: one input taking longer is a hang; -rss_limit_mb: the whole process, also per malloc.
  if "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
      -artifact_prefix="$work/$name/artifacts/" -print_final_stats=1 \
      "$work/$name/corpus" > "$work/$name/log.txt" 2>&1; then
    echo "fuzz $name: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$work/$name/log.txt" | grep -o '[0-9]*$') inputs, ok"
  else
    failed=1
    echo "fuzz $name: FAILED (log: $work/$name/log.txt)"
    grep -E 'ERROR|runtime error|property failed|SUMMARY|Test unit written' "$work/$name/log.txt" | head -20
    for artifact in "$work/$name/artifacts"/*; do
      [ -e "$artifact" ] && echo "  reproducer: $artifact (rerun: $target $artifact)"
    done
  fi
done
exit $failed
