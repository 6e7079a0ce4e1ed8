#!/usr/bin/env bash
# A bounded libFuzzer run: TARGET from the seed corpus SEEDS for RUNS runs,
# with a fixed seed. New inputs go to a scratch corpus, deleted afterwards;
# a crash, hang, leak or sanitizer report leaves its input in the working
# directory (crash-*, timeout-*, leak-*) and fails.
# Usage: run_fuzzer.sh TARGET SEEDS RUNS [LIBFUZZER FLAGS...]
set -u
target=$1 seeds=$2 runs=$3
shift 3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$target" -runs="$runs" -seed=1 -timeout=10 -rss_limit_mb=2048 \
  -close_fd_mask=3 -print_final_stats=1 \
  -artifact_prefix="$PWD/$(basename "$target")-" "$@" \
  "$scratch" "$seeds" > "$scratch.log" 2>&1
code=$?
grep -E '^(Done|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==ERROR|SUMMARY)' "$scratch.log"
if [ "$code" -ne 0 ]; then
  tail -60 "$scratch.log"
  rm -f "$scratch.log"
  echo "FAIL: $(basename "$target") exited with $code" >&2
  exit 1
fi
rm -f "$scratch.log"
