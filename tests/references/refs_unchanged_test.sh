#!/usr/bin/env bash
# `crosscheck refs` on a clean checkout: with every scene's
# declared renderers installed, nothing is written and the exit status is 0. Runs on a copy of
# the committed references so that a failure cannot change them.
# Usage: refs_unchanged_test.sh CROSSCHECK SCENES_DIR REFERENCES_DIR
set -euo pipefail
crosscheck=$1 scenes=$2 references=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$references" "$work/references"
out=$("$crosscheck" refs --scenes-dir "$scenes" --references "$work/references")
echo "$out"
summary=$(tail -n 1 <<<"$out")
for renderer in povray blender; do
  grep -q "$renderer 0 written, [0-9]* unchanged, 0 failed" <<<"$summary" || {
    echo "FAIL: $renderer's references were not all unchanged" >&2
    exit 1
  }
done
diff -r "$references" "$work/references" >/dev/null || {
  echo "FAIL: refs changed the references" >&2
  exit 1
}
echo "refs: nothing written"
