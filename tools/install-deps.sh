#!/usr/bin/env bash
# Installs, only where missing, the Debian 12 packages crosscheck builds and runs with.
# Idempotent and quiet when everything is present: `make test` and `make report` call it first.
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ make pkg-config clang-format
  # the scene loader's libFuzzer target and the sanitizer presets
  clang libclang-rt-14-dev
  # engine and harness libraries
  libembree-dev libtbb-dev libopenimageio-dev openimageio-tools libopenexr-dev libpng-dev
  nlohmann-json3-dev libcli11-dev libtinyobjloader-dev libtinygltf-dev libssl-dev
  # tests and benchmarks (gnuplot draws the bench's charts as SVG)
  libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox
  # the bad-input test's scene edits (Debian's /usr/bin/python3)
  python3
  # reference renderers
  povray blender
  # the Sunflow renderer under test (examples/renderers/sunflow): the renderer, and the JDK
  # that compiles its driver
  sunflow default-jdk-headless
  # the report's browser test (Node.js and npm below, only if the machine has none)
  chromium
)
# This machine image may ship its own Node.js and npm, which Debian's npm package conflicts with.
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "install-deps: done" >&2
fi

root="$(cd "$(dirname "$0")/.." && pwd)"

# The environment maps the scenes are lit by: Debian's blender package ships CC0 equirectangular
# studio lights (1024x512 float EXR, license.txt beside them). A scene names files inside its own
# folder and a map must have no negative texel, so each is written to scenes/maps/ (not
# committed: the package is its source) clamped at 0: their lossy DWAB compression leaves texels
# down to -0.004. Written with ZIP, which is lossless.
maps=/usr/share/blender/datafiles/studiolights/world
mkdir -p "$root/scenes/maps"
cmp -s "$maps/license.txt" "$root/scenes/maps/license.txt" ||
  cp "$maps/license.txt" "$root/scenes/maps/license.txt"
for f in "$maps"/*.exr; do
  out="$root/scenes/maps/${f##*/}"
  if [ ! -f "$out" ] || [ "$f" -nt "$out" ]; then
    oiiotool "$f" --clamp:min=0 -d float --compression zip -o "$out.tmp.exr"
    mv "$out.tmp.exr" "$out"
  fi
done

# The browser test drives Debian's Chromium with playwright-core (no browser download), pinned
# by tests/browser/package-lock.json.
if [ ! -d "$root/tests/browser/node_modules/playwright-core" ]; then
  echo "install-deps: npm ci in tests/browser" >&2
  (cd "$root/tests/browser" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi

# The three.js renderer under test (examples/renderers/threejs): three.js and the same
# playwright-core, pinned by its package-lock.json.
if [ ! -d "$root/examples/renderers/threejs/node_modules/three" ]; then
  echo "install-deps: npm ci in examples/renderers/threejs" >&2
  (cd "$root/examples/renderers/threejs" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi

# The schema test validates scenes with Ajv, pinned by tests/schema/package-lock.json.
if [ ! -d "$root/tests/schema/node_modules/ajv" ]; then
  echo "install-deps: npm ci in tests/schema" >&2
  (cd "$root/tests/schema" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi
