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
  libcpp-httplib-dev  # the `zebc view --watch` server
  libpugixml-dev      # reads SiGML (`zebc import-sigml`, `zebc check FILE.sigml`)
  chromium            # the viewer's tests open its pages in headless Chromium
  neovim              # a real LSP client: tests/nvim/lsp_client.lua drives `zebc lsp` headless
)
# The three.js BVH client test runs Node and installs three with npm; a Node
# already installed otherwise (e.g. NodeSource, which bundles npm) is kept.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# The viewer's three.js (zebc view inlines it into its pages), from npm at
# the version tools/viewer/package-lock.json pins; again when the lock changes.
viewer="$(cd "$(dirname "$0")/.." && pwd)/tools/viewer"
stamp="$viewer/node_modules/.zebc-lock"
if ! cmp -s "$viewer/package-lock.json" "$stamp"; then
  echo "install-deps: npm ci in tools/viewer" >&2
  (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error >&2)
  cp "$viewer/package-lock.json" "$stamp"
fi
