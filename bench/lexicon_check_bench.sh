#!/usr/bin/env bash
# lexicon_check_bench.sh [REPEAT] [PATH...]: the time to check a lexicon
# (issue 8): `zebc check PATH... --jobs J` (solving at the default
# parameters) run REPEAT times (default 5) with 1 job and with 2, the median
# wall time of each, and whether the two outputs are the same bytes (they
# must be: determinism). PATH defaults to examples/lexicon. Uses build/tools/zebc;
# run from anywhere. A harness rather than Google Benchmark: the unit timed is
# a whole process, as a CI job runs it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
zebc="$root/build/tools/zebc"
[[ -x "$zebc" ]] || { echo "lexicon_check_bench.sh: no zebc at $zebc (build first)" >&2; exit 2; }
repeat="${1:-5}"
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "lexicon_check_bench.sh: REPEAT must be a positive integer, not \`$repeat'" >&2; exit 2; }
shift $(( $# > 0 ? 1 : 0 ))
paths=("$@")
[[ ${#paths[@]} -gt 0 ]] || paths=(examples/lexicon)
cd "$root"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

for jobs in 1 2; do
  : > "$scratch/times.$jobs"
  for ((r = 0; r < repeat; r++)); do
    start=$(date +%s.%N)
    set +e
    "$zebc" check "${paths[@]}" --jobs "$jobs" --no-time --format json > "$scratch/out.$jobs" 2>/dev/null
    status=$?
    set -e
    end=$(date +%s.%N)
    if [[ $status -gt 1 ]]; then
      echo "lexicon_check_bench.sh: zebc check exited $status" >&2
      exit 1
    fi
    awk -v a="$start" -v b="$end" 'BEGIN { print b - a }' >> "$scratch/times.$jobs"
  done
  printf 'zebc check %s --jobs %d: median %.2f s wall over %d runs (exit %d)\n' "${paths[*]}" "$jobs" \
    "$(median < "$scratch/times.$jobs")" "$repeat" "$status"
done
if cmp -s "$scratch/out.1" "$scratch/out.2"; then
  echo "outputs with 1 and 2 jobs: the same bytes"
else
  echo "outputs with 1 and 2 jobs: DIFFERENT" >&2
  exit 1
fi
