#!/bin/sh
# A deliberately small renderer under test, the worked example of docs/testing-your-renderer.md:
# the engine with a known fault (no highlight from the light named "green") and a feature gate
# (grid area lights are declined: exit status 3 and a one-line reason on stderr).
#
#   build/bin/crosscheck report --renderer-command \
#       "$PWD/examples/renderer-under-test.sh $PWD/build/bin/crosscheck {scene} {out}"
set -eu
crosscheck=$1
scene=$2
out=$3
if grep -q '"grid_area"' "$scene"; then
    echo "grid area lights are not supported" >&2
    exit 3
fi
exec "$crosscheck" render "$scene" -o "$out" --without-term highlight:green
