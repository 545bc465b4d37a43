#!/usr/bin/env bash
# Scenes written from docs/scene-format.md and docs/references.md alone, by someone who had not
# read the code, each beside a POV-Ray 3.7 equivalent written by hand (not exported): the
# documentation must be enough to reproduce POV-Ray. Renders each scene with the engine and with
# POV-Ray and compares them: 2 steps of the 16-bit reference (step = k/65535), 0.1 % of the pixels,
# hard fail 1e-3 x the reference maximum (docs/references.md defaults).
# Usage: ./run.sh /path/to/crosscheck [scene-name ...]
# Env: POVRAY (default povray), WT (POV-Ray threads, default 1), OUT (output folder, default
# ./out). Needs oiiotool.
# Exit status: 0 if every scene passes, 1 if any scene fails, 2 on usage/tool errors.
set -u
if [ $# -lt 1 ]; then echo "usage: $0 CROSSCHECK_BINARY [scene ...]" >&2; exit 2; fi
cc="$1"; shift
case "$cc" in */*) cc="$(cd "$(dirname "$cc")" && pwd)/$(basename "$cc")" ;; *) cc="$(command -v "$cc")" ;; esac
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here" || exit 2
[ -x "$cc" ] || { echo "not executable: $cc" >&2; exit 2; }
povray="${POVRAY:-povray}"; wt="${WT:-1}"
command -v oiiotool >/dev/null || { echo "oiiotool is required" >&2; exit 2; }
if [ $# -gt 0 ]; then scenes=("$@"); else scenes=(); for f in *.json; do scenes+=("${f%.json}"); done; fi
out="${OUT:-out}"
mkdir -p "$out"
res="$out/results.txt"
printf '%-18s %2s %3s %12s %12s %14s %10s %s\n' scene N k max_err max_steps px_over_2steps pct verdict | tee "$res"
status=0
for s in "${scenes[@]}"; do
  W=$(sed -n 's/.*"width": *\([0-9]*\).*/\1/p' "$s.json" | head -1)
  H=$(sed -n 's/.*"height": *\([0-9]*\).*/\1/p' "$s.json" | head -1)
  N=$(sed -n 's/.*"supersampling": *\([0-9]*\).*/\1/p' "$s.json" | head -1); N=${N:-1}
  # supersampling N: POV-Ray renders N*W x N*H without anti-aliasing, then N x N blocks are box-averaged in float
  pov=(+I"$s.pov" +W$((N*W)) +H$((N*H)) -D -A -GA +WT"$wt")
  # 1. pre-pass: half-float EXR at k = 1 to find the maximum, then k = smallest power of two >= max (k >= 1)
  "$povray" "${pov[@]}" +O"$out/$s.pre.exr" +FE Declare=K=1 >"$out/$s.povray.log" 2>&1 || { echo "$s: povray pre-pass failed" >&2; status=1; continue; }
  max=$(oiiotool --stats "$out/$s.pre.exr" | awk '/Stats Max:/ {m=$3; if ($4>m) m=$4; if ($5>m) m=$5; print m}')
  k=$(awk -v m="$max" 'BEGIN {k=1; while (k < m) k*=2; print k}')
  # 2. reference: 16-bit linear PNG with lights, ambient light and background divided by k
  "$povray" "${pov[@]}" +O"$out/$s.pov.png" +FN16 File_Gamma=1.0 Declare=K="$k" >>"$out/$s.povray.log" 2>&1 || { echo "$s: povray failed" >&2; status=1; continue; }
  # 3. linear float image: code/65535 times k, and its statistics (the image just written: one
  # oiiotool run, which takes 0.3 CPU s to start, instead of a second one reading it back)
  if [ "$N" -gt 1 ]; then
    stats=$(oiiotool "$out/$s.pov.png" --mulc "$k" -d float --resize:filter=box "${W}x${H}" -d float -o "$out/$s.pov.exr" --printstats) || { status=1; continue; }
  else
    stats=$(oiiotool "$out/$s.pov.png" --mulc "$k" -d float -o "$out/$s.pov.exr" --printstats) || { status=1; continue; }
  fi
  # 4. engine
  "$cc" render "$s.json" -o "$out/$s.engine.exr" >"$out/$s.engine.log" 2>&1 || { echo "$s: engine failed:" >&2; cat "$out/$s.engine.log" >&2; status=1; continue; }
  # 5. compare
  fail=$(awk -v k="$k" 'BEGIN {printf "%.9g", 2*k/65535}')
  warn=$(awk -v k="$k" 'BEGIN {printf "%.9g", k/65535}')
  rmax=$(echo "$stats" | awk '/Stats Max:/ {m=$3; if ($4>m) m=$4; if ($5>m) m=$5; print m}')
  [ -n "$rmax" ] || { echo "$s: no maximum in oiiotool's statistics of the reference" >&2; status=1; continue; }
  hard=$(awk -v m="$rmax" 'BEGIN {printf "%.9g", 1e-3*m}')
  "$cc" compare "$out/$s.engine.exr" "$out/$s.pov.exr" --fail "$fail" --fail-percent 0.1 --warn "$warn" --warn-percent 0.1 \
        --hard-fail "$hard" --diff "$out/$s.diff.png" >"$out/$s.compare.txt" 2>&1
  rc=$?
  maxerr=$(awk '/Max error/ {print $4; exit}' "$out/$s.compare.txt"); maxerr=${maxerr:-0}
  over=$(awk '/over fail/ {print $1; exit}' "$out/$s.compare.txt"); over=${over:-0}
  pct=$(awk '/over fail/ {gsub(/[()%]/,"",$3); print $3; exit}' "$out/$s.compare.txt"); pct=${pct:-0}
  steps=$(awk -v e="$maxerr" -v k="$k" 'BEGIN {printf "%.3f", e*65535/k}')
  if [ "$rc" -ge 2 ]; then verdict="FAIL (compare exit $rc)"; status=1; else verdict="pass (compare exit $rc)"; fi
  printf '%-18s %2s %3s %12s %12s %14s %10s %s\n' "$s" "$N" "$k" "$maxerr" "$steps" "$over" "$pct" "$verdict" | tee -a "$res"
done
exit $status
