#!/usr/bin/env bash
# viewer_bench.sh [REPEAT] [SIGN.zbd]: the viewer's figures (issue 16) for a
# sign (default examples/immeuble.zbd), each the median of REPEAT runs
# (default 5):
#  - the page's size (`zebc view`);
#  - the page ready: from the navigation's start to the first frame drawn
#    (window.zebcViewer.readyMs) in headless Chromium, from file://;
#  - the frames drawn per second while it plays;
#  - `zebc view --watch`: from writing the file to the open page showing
#    the new compilation.
# Uses build/tools/zebc and the tests' JavaScript clients (tests/js, npm ci
# into build/bench/js the first time). A harness rather than Google
# Benchmark: what is timed is a browser and a server, as a user meets them.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
zebc="$root/build/tools/zebc"
[[ -x "$zebc" ]] || { echo "viewer_bench.sh: no zebc at $zebc (build first)" >&2; exit 2; }
repeat="${1:-5}"
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "viewer_bench.sh: REPEAT must be a positive integer" >&2; exit 2; }
sign="$(realpath "${2:-$root/examples/immeuble.zbd}")"
js="$root/build/bench/js"
mkdir -p "$js"
cp "$root"/tests/js/*.mjs "$root"/tests/js/package*.json "$js/"
[[ -d "$js/node_modules/playwright-core" ]] || (cd "$js" && npm ci --no-audit --no-fund --loglevel=error >&2)
scratch="$(mktemp -d)"
server=""
trap '[[ -n "$server" ]] && kill -INT "$server" 2>/dev/null; rm -rf "$scratch"' EXIT
median() { sort -g | awk '{ v[NR] = $1 } END { printf "%.0f\n", (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
field() { python3 -c "import json,sys; d=json.load(sys.stdin); print(eval(sys.argv[1]))" "$1"; }

"$zebc" view "$sign" -o "$scratch/page.html" >/dev/null 2>&1
echo "page: $(stat -c %s "$scratch/page.html") bytes ($(basename "$sign"))"
for ((r = 0; r < repeat; r++)); do
  node "$js/view_check.mjs" --frame-rate "$scratch/page.html" > "$scratch/check.json"
  field "d['state']['readyMs']" < "$scratch/check.json" >> "$scratch/ready"
  field "d['frame_rate']['frames_per_s']" < "$scratch/check.json" >> "$scratch/fps"
done
echo "ready (first frame drawn): median $(median < "$scratch/ready") ms"
echo "frames drawn while playing: median $(median < "$scratch/fps") per second (the animation: 25)"

# The watch server on the sign itself, saved again with the same bytes (so
# that the files it USEs resolve as they do for its author).
copy="$sign"
cp "$copy" "$scratch/saved.zbd"
"$zebc" view --watch "$copy" --port 0 > "$scratch/server.out" 2>/dev/null &
server=$!
for _ in $(seq 100); do grep -q "serving http" "$scratch/server.out" && break; sleep 0.1; done
url="$(grep -o 'http://127.0.0.1:[0-9]*/' "$scratch/server.out")"
edits=()
for ((r = 0; r < repeat; r++)); do edits+=(--edit "$copy=$scratch/saved.zbd"); done
node "$js/view_check.mjs" "${edits[@]}" "$url" > "$scratch/watch.json"
field "'\n'.join(str(e['latency_ms']) for e in d['edits'] if e['reached'])" < "$scratch/watch.json" > "$scratch/latency"
echo "watch, save to updated page: median $(median < "$scratch/latency") ms over $(wc -l < "$scratch/latency") saves"
echo "  (each compilation: $(grep -o 'in [0-9]* ms' "$scratch/server.out" | tail -n +2 | awk '{print $2}' | median) ms median; $(grep -c ': errors in' "$scratch/server.out" || true) with errors)"
