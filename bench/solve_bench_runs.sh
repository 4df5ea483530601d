#!/usr/bin/env bash
# solve_bench_runs.sh [RUNS] [JOBS...]: the time per key posture (issue 6)
# robust to a shared host: build/bench/solve_bench --repeat 5 --jobs J run
# RUNS times (default 9) for each J (default: 2, zebc's default on a 2-core
# machine, and 1), the job counts interleaved run by run, and per J the
# median, minimum and maximum of the runs' overall medians, and the median of
# their p95s. (The shared host alternates between a fast and a slow state
# for seconds at a time: one run reads either.)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bench="$root/build/bench/solve_bench"
[[ -x "$bench" ]] || { echo "solve_bench_runs.sh: no solve_bench at $bench (build first)" >&2; exit 2; }
runs="${1:-9}"
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "solve_bench_runs.sh: RUNS must be a positive integer, not \`$runs'" >&2; exit 2; }
shift $(( $# > 0 ? 1 : 0 ))
jobs=("$@")
[[ ${#jobs[@]} -gt 0 ]] || jobs=(2 1)
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for ((r = 0; r < runs; ++r)); do
  for j in "${jobs[@]}"; do
    [[ "$j" =~ ^[1-9][0-9]*$ ]] || { echo "solve_bench_runs.sh: JOBS must be positive integers, not \`$j'" >&2; exit 2; }
    "$bench" --repeat 5 --jobs "$j" | tail -1 | sed 's/.*median \([0-9.]*\) ms, p95 \([0-9.]*\) ms.*/\1 \2/' >> "$scratch/$j"
  done
done
median() { sort -n | awk '{v[NR] = $1} END {printf "%.3f", v[int((NR + 1) / 2)]}'; }
for j in "${jobs[@]}"; do
  lo=$(cut -d' ' -f1 "$scratch/$j" | sort -n | head -1)
  hi=$(cut -d' ' -f1 "$scratch/$j" | sort -n | tail -1)
  echo "solve_bench --jobs $j, $runs runs: median $(cut -d' ' -f1 "$scratch/$j" | median) ms (runs $lo-$hi), p95 $(cut -d' ' -f2 "$scratch/$j" | median) ms"
done
