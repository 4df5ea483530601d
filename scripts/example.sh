#!/usr/bin/env bash
# The main job on an example: installs what is missing, builds zebc, and
# compiles examples/immeuble.zbd ([IMMEUBLE], the thesis' example): checked,
# lowered to the typed IR (out/immeuble.ir.json), with its syntax tree
# (out/immeuble.ast.json), then solved and written as the JSON postures
# (out/immeuble.json, docs/output.md), the animation (out/immeuble.bvh,
# docs/animation.md), the SVG contact sheet (out/immeuble.svg) and the glTF
# signer (out/immeuble.gltf).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh" "$root/build"
zebc="$root/build/tools/zebc"
out="$root/out"
mkdir -p "$out"
cd "$root"
"$zebc" check --no-solve examples/immeuble.zbd
"$zebc" parse --dump-ast examples/immeuble.zbd > "$out/immeuble.ast.json"
"$zebc" ir examples/immeuble.zbd > "$out/immeuble.ir.json"
echo "wrote $out/immeuble.ast.json and $out/immeuble.ir.json"
"$zebc" compile examples/immeuble.zbd --format all -o "$out/immeuble"
