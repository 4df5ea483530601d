#!/usr/bin/env bash
# Installs the Debian packages zebc needs to build and test; does nothing when
# they are all present. Safe to run on every build.
set -euo pipefail

packages=(
  cmake g++ make
  antlr4 libantlr4-runtime-dev default-jre-headless
  libeigen3-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  python3-jsonschema  # the tests validate SARIF and JSON outputs against their schemas
)
# The three.js BVH client test runs Node and installs three with npm; a Node
# already installed otherwise (e.g. NodeSource, which bundles npm) is kept.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
