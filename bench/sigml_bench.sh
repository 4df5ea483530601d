#!/usr/bin/env bash
# bench/sigml_bench.sh [CORPUS]: the SiGML importer on a corpus (default
# ../shared/data/sigml-ngt/signs), reported in docs/sigml.md.
#
#   1. import every sign (`zebc import-sigml --summary`): the shares
#      translated fully, partly, not, and the time;
#   2. the same shares on two halves of the corpus split by a checksum of the
#      file name (no rule may be written for one gloss: both halves must
#      agree);
#   3. `zebc check` of the SiGML files themselves (translated in memory and
#      solved), with 1 and 2 jobs: the time, and the share of signs with every
#      constraint met (no Z0601, Z0602, Z0604 or Z0605), on the whole corpus
#      and on each half;
#   4. the realism rates of `zebc eval --realism` on the translations.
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
  xargs "$zebc" import-sigml --summary -o "$work/$half" < "$work/$half.txt" 2>/dev/null | sed -n 1,4p || true
done

# Signs with a solving error or warning that a constraint is not met.
unmet() { grep -oE '^[^:]+\.sigml(\.zbd)?:[0-9]+:[0-9]+: (error|warning)\[Z060(1|2|4|5)\]' "$1" | cut -d: -f1 | sort -u | wc -l; }
met_share() {
  local out=$1 count=$2
  local bad; bad=$(unmet "$out")
  echo "every constraint met: $((count - bad)) of $count ($(awk -v m=$((count - bad)) -v c="$count" 'BEGIN{printf "%.1f", 100*m/c}') %)"
}

echo "== zebc check of the SiGML files (translated and solved)"
total=$(ls "$corpus"/*.sigml | wc -l)
for jobs in 2 1; do
  t0=$(date +%s%N)
  "$zebc" check --jobs "$jobs" "$corpus" > "$work/check$jobs.txt" 2>&1 || true
  echo "check, $jobs job(s): $(seconds "$t0") s; $(grep -oE '[0-9]+ key postures' "$work/check$jobs.txt" | tail -1)"
done
met_share "$work/check2.txt" "$total"
# Of the signs with a constraint unmet, those where a joint is held at its
# limit by a constraint (Z0603, or Z0607 "held at its"): the model's
# ranges, not the search, stop them.
held=$(grep -E '^[^:]+\.sigml:[0-9]+:[0-9]+: (note|warning)\[Z060(3|7)\]: joint .* is held at its' "$work/check2.txt" | cut -d: -f1 | sort -u)
bad=$(grep -oE '^[^:]+\.sigml:[0-9]+:[0-9]+: (error|warning)\[Z060(1|2|4|5)\]' "$work/check2.txt" | cut -d: -f1 | sort -u)
echo "unmet signs with a joint held at its limit by a constraint: $(comm -12 <(echo "$held") <(echo "$bad") | grep -c . || true) of $(echo "$bad" | grep -c . || true)"
grep -oE '(error|warning)\[Z0(6|8)..\]' "$work/check2.txt" | sort | uniq -c || true
for half in a b; do
  n=$(wc -l < "$work/$half.txt")
  # Diagnostics point into the XML (`PATH.sigml:L:C`).
  grep -F -f <(sed 's|$|:|' "$work/$half.txt") "$work/check2.txt" > "$work/check_$half.txt" || true
  echo "-- half $half: $(met_share "$work/check_$half.txt" "$n")"
done

echo "== realism (zebc eval --realism on the translations)"
"$zebc" eval --realism "$work/all" 2>/dev/null | sed -n 1,8p || true
