#!/usr/bin/env bash
# The main job on an example: installs what is missing, builds zebc, and
# compiles examples/immeuble.zbd ([IMMEUBLE], the thesis' example): checked,
# lowered to the typed IR (out/immeuble.ir.json), with its syntax tree
# (out/immeuble.ast.json), then solved and written as the JSON postures
# (out/immeuble.json, docs/output.md), the animation (out/immeuble.bvh,
# docs/animation.md), the SVG contact sheet (out/immeuble.svg), the glTF
# signer (out/immeuble.gltf) and the 3D viewer's page (out/immeuble.html,
# docs/viewer.md: open it in a browser). Only zebc itself is built, not the
# tests and benchmarks (scripts/test.sh builds those).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh" "$root/build" --target zebc
zebc="$root/build/tools/zebc"
out="$root/out"
mkdir -p "$out"
cd "$root"
"$zebc" check --no-solve examples/immeuble.zbd
"$zebc" parse --dump-ast examples/immeuble.zbd > "$out/immeuble.ast.json"
"$zebc" ir examples/immeuble.zbd > "$out/immeuble.ir.json"
echo "wrote $out/immeuble.ast.json and $out/immeuble.ir.json"
"$zebc" compile examples/immeuble.zbd --format all -o "$out/immeuble"
echo "open the signer in a browser: file://$out/immeuble.html"
