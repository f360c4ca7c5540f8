#!/usr/bin/env bash
# The parallel speed-up of `tugsim sweep`: a sweep run with --jobs 1 and with --jobs N (default
# 2), each into a fresh folder, REPEATS times (default 2), printing the wall times, the load
# average before each run and the ratio of the best times; checks that the tables are identical.
# Run on an otherwise quiet machine (load average < 0.5), after `cargo build --release`:
#   bash scripts/sweep_speedup.sh [SWEEP_FILE] [N] [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
file=${1:-assets/sweeps/failure_manoeuvre.toml}
jobs=${2:-2}
repeats=${3:-2}
bin=${TUGSIM_BIN:-./target/release/tugsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
best() { sort -g | head -1; }
declare -A times
for r in $(seq "$repeats"); do
  for j in 1 "$jobs"; do
    rm -rf "$tmp/$j"
    load=$(cut -d' ' -f1 /proc/loadavg)
    start=$(date +%s.%N)
    "$bin" sweep "$file" --jobs "$j" --out "$tmp/$j" --quiet >/dev/null || true
    end=$(date +%s.%N)
    t=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
    times[$j]="${times[$j]:-} $t"
    printf 'run %d, --jobs %d: %.2f s (load average before: %s)\n' "$r" "$j" "$t" "$load"
  done
done
cmp -s "$tmp/1/sweep.csv" "$tmp/$jobs/sweep.csv" && echo "tables identical" || { echo "tables differ"; exit 1; }
t1=$(tr ' ' '\n' <<<"${times[1]}" | grep . | best)
tn=$(tr ' ' '\n' <<<"${times[$jobs]}" | grep . | best)
printf 'best --jobs 1: %.2f s, best --jobs %d: %.2f s, speed-up %.2f on %d cores\n' "$t1" "$jobs" "$tn" "$(awk -v a="$t1" -v b="$tn" 'BEGIN { print a / b }')" "$(nproc)"
