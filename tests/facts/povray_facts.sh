#!/usr/bin/env bash
# The POV-Ray 3.7 facts of docs/povray-facts.md that no canonical scene exercises, because the
# exporter relies on them to refuse a feature or to write every value explicitly. Each probe
# renders two small scenes and states whether their pixels are equal: "same" must give identical
# images, "differs" a difference (the control that shows the probe scene can see the rule).
# The images are 16-bit binary PPMs (+FP16): their last 32 x 24 x 3 x 2 bytes are the pixels, so
# that two images have the same pixels exactly when those bytes are the same (the header before
# them holds the render's date). cmp compares them: an image tool such as idiff takes 0.3 CPU s
# to start, most of this test's processor time for its 15 comparisons.
# Usage: povray_facts.sh [WORK_DIR]. Env: POVRAY (default povray).
# Exit status: 0 if every probe holds, 1 if one does not, 2 if a tool is missing or fails.
set -u
povray="${POVRAY:-povray}"
work="${1:-$(mktemp -d)}"
mkdir -p "$work"
command -v "$povray" >/dev/null || { echo "povray not found" >&2; exit 2; }

# A lit sphere on a floor, seen by a perspective camera. $1 = the light, $2 = the sphere's finish,
# $3 = the floor's finish, $4 = global settings, $5 = "none" for no `#version` line, $6 = the sphere's extra,
# $7 = the sphere's pigment.
version_line() { [ "$1" = none ] || echo '#version 3.7;'; }

scene() {
    cat <<POV
$(version_line "${5:-}")
global_settings { assumed_gamma 1.0 ${4:-} }
camera { perspective location <0, 1.5, -5> right x*4/3 up y direction z angle 50 look_at <0, 0.6, 0> }
background { rgb <0.1, 0.2, 0.3> }
light_source { $1 }
sphere { <0, 1, 0>, 1 pigment { ${7:-rgb <0.8, 0.4, 0.2>} } ${2} ${6:-} }
plane { y, 0 pigment { rgb <0.5, 0.6, 0.7> } ${3} }
POV
}

render() {  # $1 = name; the scene on stdin. One thread, two for the "threads" probe's second scene.
    local threads=1
    [ "$1" = threads.b ] && threads=2
    cat >"$work/$1.pov"
    "$povray" +I"$work/$1.pov" +O"$work/$1.ppm" +W32 +H24 -D -V -GS -GR -A -J +FP16 File_Gamma=1.0 \
        +WT$threads >"$work/$1.log" 2>&1 || { echo "povray failed on $1:" >&2; tail -5 "$work/$1.log" >&2; exit 2; }
    # The header's last lines: the size and the 16-bit maximum, then the pixels.
    head -c 512 "$work/$1.ppm" | grep -aqx '32 24' && head -c 512 "$work/$1.ppm" | grep -aqx 65535 ||
        { echo "povray wrote no 16-bit 32x24 PPM for $1" >&2; exit 2; }
    tail -c $pixel_bytes "$work/$1.ppm" >"$work/$1.pixels"
}
pixel_bytes=$((32 * 24 * 3 * 2))

status=0
# probe NAME same|differs FACT A-ARGS... -- B-ARGS...: renders scene A-ARGS and scene B-ARGS (the
# arguments of scene()) and checks that their pixels are equal, or that they differ.
probe() {
    local name=$1 want=$2 fact=$3 a=() b=() got
    shift 3
    while [ "$1" != -- ]; do a+=("$1"); shift; done
    shift
    b=("$@")
    scene "${a[@]}" | render "$name.a"
    scene "${b[@]}" | render "$name.b"
    cmp -s "$work/$name.a.pixels" "$work/$name.b.pixels"
    case $? in 0) got=same ;; 1) got=differs ;; *) echo "cmp failed on $name" >&2; exit 2 ;; esac
    if [ "$got" = "$want" ]; then
        echo "ok     $name: $fact"
    else
        echo "FAILED $name: $fact (expected $want, got $got)"
        status=1
    fi
}

lit='<3, 5, -4>, rgb 1'
plain='finish { ambient 0 diffuse 1 }'
shiny='finish { ambient 0 diffuse 1 phong 0.8 phong_size 20 }'
glass='rgbt <0.8, 0.4, 0.2, 0.6>'
filter='rgbf <0.8, 0.4, 0.2, 0.6>'
mirror='finish { ambient 0 diffuse 0.5 reflection { rgb 0.5 } }'
matte='finish { ambient 0 diffuse 0.5 }'
cone='spotlight radius 4 falloff 6 tightness 0 point_at <0, 1, 0>'

# §4.4: a shadowless light gives diffuse light only, no highlight.
probe shadowless same "a shadowless light adds no phong highlight" \
    "$lit shadowless" "$shiny" "$plain" -- "$lit shadowless" "$plain" "$plain"
probe shadowed-highlight differs "control: an ordinary light adds it" \
    "$lit" "$shiny" "$plain" -- "$lit" "$plain" "$plain"

# §4.4: `shadowless` after a spotlight's keywords makes it an omni fill light: the cone is lost.
probe spot-shadowless same "a spotlight made shadowless lights like an omni fill light" \
    "$lit $cone shadowless" "$plain" "$plain" -- "$lit shadowless" "$plain" "$plain"
probe spot-cone differs "control: with shadows, the cone limits the light" \
    "$lit $cone" "$plain" "$plain" -- "$lit" "$plain" "$plain"

# §3.3: an empty finish is ambient 0.1, diffuse 0.6, no highlight, no reflection.
probe finish-defaults same "the finish defaults are ambient 0.1 and diffuse 0.6" \
    "$lit" "finish { }" "$plain" -- \
    "$lit" "finish { ambient 0.1 diffuse 0.6 brilliance 1 phong 0 specular 0 reflection 0 }" "$plain"
probe finish-control differs "control: diffuse 0.61 is seen" \
    "$lit" "finish { }" "$plain" -- "$lit" "finish { ambient 0.1 diffuse 0.61 }" "$plain"

# §3.4: max_trace_level 1 traces no reflected ray.
probe trace-level-1 same "max_trace_level 1: the floor's reflection is black" \
    "$lit" "$plain" "$mirror" "max_trace_level 1" -- "$lit" "$plain" "$matte" "max_trace_level 1"
probe trace-level-2 differs "control: max_trace_level 2 reflects the sphere" \
    "$lit" "$plain" "$mirror" "max_trace_level 2" -- "$lit" "$plain" "$matte" "max_trace_level 2"

# §8.1: every object has an interior, ior 1 by default: a transmitting sphere without interior is
# the sphere with interior { ior 1 }.
probe default-interior same "an object without interior has interior { ior 1 }" \
    "$lit" "$plain" "$plain" "max_trace_level 5" "" "" "$glass" -- \
    "$lit" "$plain" "$plain" "max_trace_level 5" "" "interior { ior 1 }" "$glass"
probe refracting-interior differs "control: ior 1.5 refracts" \
    "$lit" "$plain" "$plain" "max_trace_level 5" "" "interior { ior 1.5 }" "$glass" -- \
    "$lit" "$plain" "$plain" "max_trace_level 5" "" "" "$glass"

# §1.1: without `#version 3.7` another opacity formula applies (and the gamma rules of 3.6).
probe version differs "a file without #version 3.7 renders differently" \
    "$lit" "$plain" "$plain" "max_trace_level 5" "" "" "$filter" -- \
    "$lit" "$plain" "$plain" "max_trace_level 5" none "" "$filter"

# §1.4: the image does not depend on POV-Ray's thread count (a scene with shadows and a mirror):
# the "a" scene renders with one thread, the "b" scene with two.
probe threads same "one thread or two render the same image" \
    "$lit" "$shiny" "$mirror" "max_trace_level 5" -- "$lit" "$shiny" "$mirror" "max_trace_level 5"

exit $status
