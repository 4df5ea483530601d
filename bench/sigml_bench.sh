#!/usr/bin/env bash
# bench/sigml_bench.sh [CORPUS] [EVERY]: the SiGML importer on a corpus
# (default ../shared/data/sigml-ngt/signs), reported in docs/sigml.md.
#
#   1. import every sign (`zebc import-sigml --summary`): shares translated
#      fully, partly, not, and the time;
#   2. the same shares on two halves of the corpus split by a checksum of the
#      file name (no rule may be written for one gloss: both halves must
#      agree);
#   3. `zebc check --no-solve` of the translations with 1 and 2 jobs;
#   4. every EVERY-th translated sign (default 10) solved (`zebc check`, 2
#      jobs): the share with every constraint met (no Z0601, Z0602, Z0604 or
#      Z0605), the solving time per key posture, and the realism rates of
#      `zebc eval --realism` on them.
# Uses build/tools/zebc (scripts/build.sh builds it).
set -euo pipefail
cd "$(dirname "$0")/.."
corpus="${1:-../shared/data/sigml-ngt/signs}"
every="${2:-10}"
zebc=build/tools/zebc
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/all" "$work/a" "$work/b" "$work/sample"

seconds() { local t0=$1; echo "$(( ($(date +%s%N) - t0) / 1000000 ))" | awk '{printf "%.1f", $1 / 1000}'; }

echo "== import ($corpus)"
t0=$(date +%s%N)
"$zebc" import-sigml --summary "$corpus" -o "$work/all" 2>/dev/null | sed -n 1,4p || true
echo "import: $(seconds "$t0") s"

echo "== the two halves (file name checksum even / odd)"
for f in "$corpus"/*.sigml; do
  if (( $(printf '%s' "$(basename "$f")" | cksum | cut -d' ' -f1) % 2 == 0 )); then echo "$f" >> "$work/a.txt"; else echo "$f" >> "$work/b.txt"; fi
done
for half in a b; do
  echo "-- half $half"
  xargs "$zebc" import-sigml --summary < "$work/$half.txt" 2>/dev/null | sed -n 1,4p || true
done

echo "== check --no-solve"
for jobs in 1 2; do
  t0=$(date +%s%N)
  "$zebc" check --no-solve --jobs "$jobs" "$work/all" > /dev/null 2>&1 || true
  echo "check --no-solve, $jobs job(s): $(seconds "$t0") s"
done

echo "== solved: every ${every}th sign"
ls "$work/all"/*.zbd | awk -v n="$every" 'NR % n == 0' | xargs -I{} cp {} "$work/sample/"
count=$(ls "$work/sample" | wc -l)
t0=$(date +%s%N)
"$zebc" check --jobs 2 "$work/sample" > "$work/check.txt" 2>&1 || true
elapsed=$(seconds "$t0")
unmet=$(grep -oE '^[^:]+\.zbd:[0-9]+:[0-9]+: (error|warning)\[Z060(1|2|4|5)\]' "$work/check.txt" | cut -d: -f1 | sort -u | wc -l)
postures=$(grep -oE '[0-9]+ key postures' "$work/check.txt" | tail -1 | cut -d' ' -f1)
echo "signs solved: $count, every constraint met: $((count - unmet)) ($(awk -v m=$((count - unmet)) -v c="$count" 'BEGIN{printf "%.1f", 100*m/c}') %)"
echo "solving: $elapsed s for $postures key postures with 2 jobs"
grep -oE '(error|warning)\[Z06..\]' "$work/check.txt" | sort | uniq -c || true
echo "== realism (zebc eval --realism on the solved sample)"
"$zebc" eval --realism "$work/sample" --worst 0 2>/dev/null | sed -n 1,12p || true
