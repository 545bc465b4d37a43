#!/usr/bin/env bash
# Bad input, clear errors: every input class of docs/bad-input.md is made here (none is in the
# repository), run through the command line, and must exit with the documented code, name the
# problem, and write nothing. Usage: bad_input_test.sh CROSSCHECK SCENES_DIR REFERENCES_DIR
set -u
B=$1 S=$2 R=$3
dir=$(mktemp -d /tmp/crosscheck-bad-XXXXXX)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
passed=0 failed=0
# Debian's python3 (tools/install-deps.sh) edits the scenes: a version manager's shim found first on
# PATH can take half a second a call.
python3() { /usr/bin/python3 "$@"; }

expect() {  # expect NAME CODE PATTERN -- command...
  local name=$1 code=$2 pattern=$3; shift 4
  "$@" > out.txt 2> err.txt
  local got=$?
  if [ "$got" -eq "$code" ] && grep -qE -- "$pattern" out.txt err.txt && [ ! -e x.exr ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL $name: exit $got (expected $code), looked for /$pattern/ in:"; cat out.txt err.txt
  fi
}

edit() {  # edit OUT PYTHON-STATEMENT: a canonical scene with one change
  python3 -c "import json,sys; j=json.load(open('$S/lambert-point.json')); $2; json.dump(j,open('$1','w'))"
}

printf '{"crosscheck_scene": 1,\n  "image": {"width": 8,,}' > malformed.json
python3 -c "import json; j=json.load(open('$S/blender-plastic.json')); j['meta']['references']=['blender','povray']; json.dump(j,open('refused.json','w'))"
edit unknownrenderer.json "j['meta']['references']=['povray','mitsuba']"
edit noreferences.json "del j['meta']['references']"
edit wrongtype.json "j['image']['width']='wide'"
edit unknown.json "j['lights'][0]['colour']=[1,1,1]"
edit missing.json "del j['camera']['up']"
edit negradius.json "j['objects'][0]['radius']=-1"
python3 -c "import json; j=json.load(open('$S/blender-ggx-ramp.json')); j['crosscheck_scene']=3; json.dump(j,open('twinv3.json','w'))"
python3 -c "import json; j=json.load(open('$S/blender-ggx-ramp.json')); [m.update({'diffuse': [0.5, 0.5, 0.5]}) or m.pop('glossy', None) for m in j['materials'].values()]; json.dump(j,open('twinnoglossy.json','w'))"
edit fov.json "j['camera']['fov_degrees']=180"
edit zeroup.json "j['camera']['up']=[0,0,0]"
edit exponent.json "j['materials']['white']['highlight']={'model':'phong','weight':[1,1,1],'exponent':-1,'times_n_dot_l':False}"
edit missingmesh.json "j['objects']=[{'name':'m','type':'mesh','material':'white','file':'missing.obj'}]"
edit brokenmesh.json "j['objects']=[{'name':'m','type':'mesh','material':'white','file':'broken.obj'}]"
edit brokenglb.json "j['objects']=[{'name':'m','type':'mesh','material':'white','file':'broken.glb'}]"
edit escape.json "j['objects']=[{'name':'m','type':'mesh','material':'white','file':'../../etc/passwd'}]"
python3 -c "import json; j=json.load(open('$S/glass-sphere.json')); j['crosscheck_scene']=1; json.dump(j,open('v1transmission.json','w'))"
python3 -c "import json; j=json.load(open('$S/glass-sphere.json')); j['materials']['glass']['transmission']['filter']=1.2; json.dump(j,open('filter.json','w'))"
python3 -c "import json; j=json.load(open('$S/glass-sphere.json')); [o.pop('interior') for o in j['objects'] if o['name']=='glass']; json.dump(j,open('nointerior.json','w'))"
python3 -c "import json; j=json.load(open('$S/glass-sphere.json')); j['meta']['references']=['povray','blender']; j.pop('ambient_light'); j.pop('background'); j['materials']={'glass': {'transmission': j['materials']['glass']['transmission']}}; j['objects']=[o for o in j['objects'] if o['name']=='glass']; json.dump(j,open('glassblender.json','w'))"
envscene() {  # envscene OUT MAP: lambert-point lit by the map MAP instead of its lights
  python3 -c "import json; j=json.load(open('$S/lambert-point.json')); j['crosscheck_scene']=3; j['meta'].pop('tolerance'); j['meta'].pop('references'); j['environment']={'file':'$2','strength':1,'rotation_degrees':0,'interpolation':'closest','visible_to_camera':False,'sampling':'importance','samples':1,'seed':0}; json.dump(j,open('$1','w'))"
}
# The test's images from one oiiotool run (each run takes 0.3 CPU s to start): a reference made
# smaller, then float maps.
oiiotool "$R/povray/lambert-point.exr" --resize 80x60 -o small.exr \
    --pattern constant:color=0.5,-0.01,0.5 8x4 3 -d float -o negative.exr \
    --pattern constant:color=0.5,0.5,0.5 8x8 3 -o square.exr \
    --pattern constant:color=0.5,0.5,0.5 8x4 3 -o grey.exr -o goodmap.exr
envscene envmissing.json missing.exr
envscene envnegative.json negative.exr
envscene envsquare.json square.exr
envscene envglass.json grey.exr
python3 -c "import json; j=json.load(open('envglass.json')); j['materials']['white']['transmission']={'color':[1,1,1],'filter':0,'transmit':0.5,'conserve_energy':False}; j['max_trace_level']=2; j['objects'][0]['interior']={'ior':1.5}; json.dump(j,open('envglass.json','w'))"
lightfield() {  # lightfield OUT PYTHON-STATEMENT: lightfield-panel with one change
  python3 -c "import json; j=json.load(open('$S/lightfield-panel.json')); t=j['lights'][0]['table']; $2; json.dump(j,open('$1','w'))"
}
lightfield lfnegative.json "t['radiance'][4][2]=-0.25"
lightfield lfsize.json "t['radiance'].pop()"
lightfield lfversion.json "j['crosscheck_scene']=3"
lightfield lfdirection.json "t['theta_cells']=2; t['radiance']=[e for e in t['radiance'] for k in (0, 1)]; t['radiance'][1]=[0, 0, 0]"
merlscene() {  # merlscene OUT TABLE VERSION: lambert-point's material a measured table instead
  python3 -c "import json; j=json.load(open('$S/lambert-point.json')); j['crosscheck_scene']=$3; j['meta'].pop('tolerance'); j['meta'].pop('references'); j['materials']['white']={'measured':{'file':'$2','lookup':'trilinear','weight':[1,1,1]}}; json.dump(j,open('$1','w'))"
}
"$B" tabulate ggx --roughness 0.5 -o good.binary > /dev/null
python3 -c "
import struct
b=open('good.binary','rb').read()
open('short.binary','wb').write(b[:-8])
open('dims.binary','wb').write(struct.pack('<3i',90,90,181)+b[12:])
n=90*90*180; i=12+(n+7)*8
open('nan.binary','wb').write(b[:i]+struct.pack('<d',float('nan'))+b[i+8:])"
merlscene merlshort.json short.binary 4
merlscene merldims.json dims.binary 4
merlscene merlnan.json nan.binary 4
merlscene merlv3.json good.binary 3
merlscene merlescape.json ../good.binary 4
merlscene merlpovray.json good.binary 4
# Pairs no reference renderer makes (docs/coverage.md, "Interacting pairs"): lambert-point at
# version 4 with one change each.
pair() {  # pair OUT PYTHON-STATEMENT
  edit "$1" "j['crosscheck_scene']=4; j['meta'].pop('tolerance'); j['meta'].pop('references'); w=j['materials']['white']; env={'file':'goodmap.exr','strength':1,'rotation_degrees':0,'interpolation':'closest','visible_to_camera':False,'sampling':'importance','samples':1,'seed':0}; gi={'bounces':1,'samples':1,'seed':0}; rect={'name':'panel','type':'rect_area','center':[0,4,0],'axis1':[1,0,0],'axis2':[0,0,-1],'intensity':[1,1,1],'samples':1,'seed':0,'shadows':True}; $2"
}
pair pairgiward.json "j['global_illumination']=gi; w['glossy']={'model':'ward','weight':[0.3,0.3,0.3],'alpha_x':0.2,'alpha_y':0.2,'tangent':[1,0,0]}"
pair pairgimeasured.json "j['global_illumination']=gi; j['materials']['white']={'measured':{'file':'good.binary','lookup':'nearest','weight':[1,1,1]}}"
pair pairgigrid.json "j['global_illumination']=gi; j['lights'][0].update(type='grid_area', center=[3,4,4], axis1=[1,0,0], axis2=[0,0,1], samples1=2, samples2=2, falloff={'type':'inverse_square'}); j['lights'][0].pop('position')"
pair pairenvphong.json "j['environment']=env; w['highlight']={'model':'phong','weight':[0.3,0.3,0.3],'exponent':20,'times_n_dot_l':False}"
pair pairenvblinn.json "j['environment']=env; w['highlight']={'model':'blinn_phong','weight':[0.3,0.3,0.3],'exponent':20,'times_n_dot_l':False}"
pair pairenvward.json "j['environment']=env; w['glossy']={'model':'ward','weight':[0.3,0.3,0.3],'alpha_x':0.2,'alpha_y':0.2,'tangent':[1,0,0]}"
pair pairenvmeasured.json "j['environment']=env; j['materials']['white']={'measured':{'file':'good.binary','lookup':'nearest','weight':[1,1,1]}}"
pair pairmirrorrect.json "w['mirror']=[0.5,0.5,0.5]; j['max_trace_level']=4; j['lights'].append(rect)"
pair pairmirrorfield.json "w['mirror']=[0.5,0.5,0.5]; j['max_trace_level']=4; rect.update(type='light_field', interpolation='closest', table={'u_cells':1,'v_cells':1,'theta_cells':1,'phi_cells':1,'radiance':[[1,1,1]]}); j['lights'].append(rect)"
python3 -c "import json; j=json.load(open('merlpovray.json')); j['meta']['tolerance']={'fail_steps':2,'fail_percent':0.1,'hard_fail':0.001,'reason':'r'}; j['meta']['references']=['povray']; json.dump(j,open('merlpovray.json','w')); j['meta']['references']=['blender']; json.dump(j,open('merlblender.json','w'))"
sed 's/"radius": 1/"radius": NaN/' "$S/lambert-point.json" > nan.json
sed 's/"radius": 1/"radius": 1e999/' "$S/lambert-point.json" > inf.json
: > empty.json
printf 'v 0 0 0\nv 1 0 0\nf 1 2 9\n' > broken.obj
printf 'glTF but truncated' > broken.glb
: > empty.exr
head -c 300 "$R/povray/lambert-point.exr" > truncated.exr
cp "$R/povray/lambert-point.exr" corrupt.exr
size=$(stat -c %s corrupt.exr)
printf 'garbagegarbagegarbage' | dd of=corrupt.exr bs=1 seek=$((size - 2000)) conv=notrunc 2>/dev/null
printf '#!/bin/sh\necho "POV-Ray 3.7.0.10" >&2\n[ "$1" = --version ] && exit 0\necho "parser blew up" >&2\nkill -SEGV $$\n' > crashing-povray
printf '#!/bin/sh\necho "POV-Ray 3.7.0.10" >&2\n[ "$1" = --version ] && exit 0\nsleep 60\n' > hanging-povray
chmod +x crashing-povray hanging-povray
mkdir badbench
printf '{"points": [{"scene": "s", "method": "engine", "config": "c", "median_s": "fast", "rms_error": 0}], "perf": []}' > badbench/bench.json

expect "malformed JSON" 2 'malformed.json: \(document root\): malformed JSON at line 2, column 24' -- "$B" render malformed.json -o x.exr
expect "empty file" 2 'malformed JSON at line 1' -- "$B" render empty.json -o x.exr
expect "wrong type" 2 '/image/width: got "wide", expected an integer' -- "$B" render wrongtype.json -o x.exr
expect "unknown key" 2 '/lights/0/colour: unknown key "colour"' -- "$B" render unknown.json -o x.exr
expect "missing key" 2 '/camera/up: missing required key "up"' -- "$B" render missing.json -o x.exr
expect "NaN" 2 'malformed JSON at line [0-9]+, column [0-9]+' -- "$B" render nan.json -o x.exr
expect "number overflow" 2 "number overflow parsing '1e999'" -- "$B" render inf.json -o x.exr
expect "negative radius" 2 '/objects/0/radius: got -1, expected a length in \(0, 1e6\]' -- "$B" render negradius.json -o x.exr
expect "field of view" 2 '/camera/fov_degrees: got 180, expected a number in \(0, 180\)' -- "$B" render fov.json -o x.exr
expect "zero-length up" 2 '/camera/up: got \[0, 0, 0\], expected a non-zero direction' -- "$B" render zeroup.json -o x.exr
expect "negative exponent" 2 '/highlight/exponent: got -1, expected a number >= 0' -- "$B" render exponent.json -o x.exr
expect "missing mesh file" 2 '/objects/0/file: .*cannot read' -- "$B" render missingmesh.json -o x.exr
expect "malformed mesh file" 2 'Vertex indices out of bounds' -- "$B" render brokenmesh.json -o x.exr
expect "malformed .glb mesh file" 2 '/objects/0/file: got "broken.glb", expected a .glb file crosscheck reads \(.*broken.glb: tinygltf cannot read it' -- "$B" render brokenglb.json -o x.exr
expect "mesh path escapes" 2 'expected a path inside the scene' -- "$B" render escape.json -o x.exr
expect "environment map missing" 2 '/environment/file: got "missing.exr", expected a readable float EXR file' -- "$B" render envmissing.json -o x.exr
expect "environment map negative" 2 'expected a map of finite radiances in \[0, 1e15\] \(.*negative.exr has -0.010000 at texel \(0, 0\) channel 1\)' -- "$B" render envnegative.json -o x.exr
expect "environment map not 2:1" 2 'expected an equirectangular map, width = 2 x height \(.*square.exr is 8x8\)' -- "$B" render envsquare.json -o x.exr
expect "transmission under an environment" 2 'envglass.json: /materials/white/transmission: .*no reference renderer makes the pair' -- "$B" render envglass.json -o x.exr
expect "light field table negative" 2 'lfnegative.json: /lights/0/table/radiance/4/2: got -0.25, expected a number in \[0, 1e6\]' -- "$B" render lfnegative.json -o x.exr
expect "light field table size" 2 '/lights/0/table/radiance: got .*, expected an array of 6 \[r, g, b\] entries' -- "$B" render lfsize.json -o x.exr
expect "light field in a version 3 scene" 2 'lfversion.json: /lights/0/type: "light_field" is a light type of scene format version 4' -- "$B" render lfversion.json -o x.exr
expect "Blender refuses a direction-dependent light field" 2 'lfdirection.json: /meta/references/0: "blender" cannot reproduce this scene exactly: .*a light field whose radiance varies with direction' -- "$B" refs --references refs lfdirection.json
expect "measured table too short" 2 'merlshort.json: /materials/white/measured/file: got "short.binary", expected a MERL table \(.*short.binary: a MERL table has 34992012 bytes .*this file has 34992004\)' -- "$B" render merlshort.json -o x.exr
expect "measured table dimensions" 2 '/materials/white/measured/file: .*dimensions 90 90 181, expected 90 90 180' -- "$B" render merldims.json -o x.exr
expect "measured table NaN" 2 '/materials/white/measured/file: .*entry 1458007 \(channel G, theta_half 0, theta_diff 0, phi_diff 7\) is nan, expected a finite number' -- "$B" render merlnan.json -o x.exr
expect "version 4 key in a version 3 scene" 2 'merlv3.json: /materials/white/measured: a key of scene format version 4' -- "$B" render merlv3.json -o x.exr
expect "measured twin in a version 3 scene" 2 'twinv3.json: /meta/measured_twin: a key of scene format version 4' -- "$B" render twinv3.json -o x.exr
expect "measured twin without a glossy lobe" 2 'twinnoglossy.json: /meta/measured_twin: .*a glossy lobe in the scene for meta.measured_twin to tabulate' -- "$B" render twinnoglossy.json -o x.exr
expect "measured table path escapes" 2 '/materials/white/measured/file: got "../good.binary", expected a path inside the scene' -- "$B" render merlescape.json -o x.exr
expect "POV-Ray refuses a measured BRDF" 2 'merlpovray.json: /meta/references/0: "povray" cannot reproduce this scene exactly: material .white.: a measured BRDF' -- "$B" refs --references refs merlpovray.json
expect "Blender refuses a measured BRDF" 2 'merlblender.json: /meta/references/0: "blender" cannot reproduce this scene exactly: material .white.: a measured BRDF' -- "$B" refs --references refs merlblender.json
expect "Ward lobe with global illumination" 2 'pairgiward.json: /materials/white/glossy/model: got "ward": a Ward lobe with global_illumination has no reference renderer: POV-Ray has no path tracing .* Cycles has no Ward BSDF' -- "$B" render pairgiward.json -o x.exr
expect "measured BRDF with global illumination" 2 'pairgimeasured.json: /materials/white/measured: got .*: a measured BRDF with global_illumination has no reference renderer: .*no tabulated BSDF' -- "$B" render pairgimeasured.json -o x.exr
expect "grid area light with global illumination" 2 'pairgigrid.json: /lights/0/type: got "grid_area": a grid area light with global_illumination has no reference renderer: ' -- "$B" render pairgigrid.json -o x.exr
expect "Phong highlight under an environment" 2 'pairenvphong.json: /materials/white/highlight/model: got "phong": a Phong or Blinn-Phong highlight under an environment has no reference renderer: POV-Ray has no environment light' -- "$B" render pairenvphong.json -o x.exr
expect "Blinn-Phong highlight under an environment" 2 'pairenvblinn.json: /materials/white/highlight/model: got "blinn_phong": ' -- "$B" render pairenvblinn.json -o x.exr
expect "Ward lobe under an environment" 2 'pairenvward.json: /materials/white/glossy/model: got "ward": a Ward lobe under an environment has no reference renderer: ' -- "$B" render pairenvward.json -o x.exr
expect "measured BRDF under an environment" 2 'pairenvmeasured.json: /materials/white/measured: got .*: a measured BRDF under an environment has no reference renderer: ' -- "$B" render pairenvmeasured.json -o x.exr
expect "rect_area light with a mirror" 2 'pairmirrorrect.json: /lights/1/type: got "rect_area": a rect_area or light_field light with a mirror has no reference renderer: .*Cycles shows the emitter in the mirror' -- "$B" render pairmirrorrect.json -o x.exr
expect "light field with a mirror" 2 'pairmirrorfield.json: /lights/1/type: got "light_field": a rect_area or light_field light with a mirror has no reference renderer: ' -- "$B" render pairmirrorfield.json -o x.exr
expect "version 2 key in a version 1 scene" 2 'v1transmission.json: /materials/glass/transmission: a key of scene format version 2' -- "$B" render v1transmission.json -o x.exr
expect "filter out of range" 2 '/materials/glass/transmission/filter: got 1.2, expected a number in \[0, 1\]' -- "$B" render filter.json -o x.exr
expect "transmission without interior" 2 '/objects/5/interior: missing required key "interior"' -- "$B" render nointerior.json -o x.exr
expect "Blender refuses transmission" 2 'glassblender.json: /meta/references/1: "blender" cannot reproduce this scene exactly: .*transmission' -- "$B" refs --references refs glassblender.json
expect "missing scene" 2 'cannot read the scene file' -- "$B" render nothere.json -o x.exr
expect "declared renderer refuses" 2 'refused.json: /meta/references/1: "povray" cannot reproduce this scene exactly: .*glossy' -- "$B" refs --references refs refused.json
expect "unknown reference renderer" 2 '/meta/references/1: got "mitsuba", expected the name of a reference renderer' -- "$B" check unknownrenderer.json --references "$R"
expect "tolerance without references" 2 '/meta/references: missing required key "references"' -- "$B" report --out x.exr --scenes-dir . --scenes noreferences --references "$R" --no-attribution --no-stability
expect "empty image" 4 'empty.exr: cannot read image' -- "$B" compare empty.exr "$R/povray/lambert-point.exr"
expect "truncated image" 4 'truncated.exr: cannot read image' -- "$B" compare truncated.exr "$R/povray/lambert-point.exr"
expect "corrupted image" 4 'corrupt.exr: cannot read image' -- "$B" compare corrupt.exr "$R/povray/lambert-point.exr"
expect "wrong size" 3 'size mismatch: 80x60 vs 160x120' -- "$B" compare small.exr "$R/povray/lambert-point.exr"
expect "povray missing" 1 'povray not found' -- "$B" refs --povray /nonexistent/povray --references refs "$S/lambert-point.json"
expect "povray crashes" 1 'killed by signal 11.*' -- "$B" refs --povray ./crashing-povray --references refs "$S/lambert-point.json"
expect "povray crash stderr" 1 'parser blew up' -- "$B" refs --povray ./crashing-povray --references refs "$S/lambert-point.json"
expect "povray hangs" 1 'timed out after 2 s' -- "$B" refs --povray ./hanging-povray --timeout 2 --references refs "$S/lambert-point.json"
expect "unwritable folder" 1 'cannot write' -- "$B" render "$S/lambert-point.json" -o /nonexistent-dir/x.exr
expect "output under a file" 1 'Not a directory' -- "$B" render "$S/lambert-point.json" -o /etc/passwd/x.exr
expect "unsupported output format" 2 'expected a file name ending in .exr or .png' -- "$B" render "$S/lambert-point.json" -o x.tif
expect "malformed bench.json" 2 'badbench/bench.json: /points/0/median_s: got "fast", expected a number' -- "$B" report --bench badbench --out x.exr --scenes lambert-point --scenes-dir "$S" --references "$R" --no-attribution --no-stability
expect "unknown term to leave out" 2 'without-term bogus: expected diffuse\|highlight\[:LIGHT\]' -- "$B" render "$S/lambert-point.json" -o x.exr --without-term bogus
expect "bad option" 2 'spp' -- "$B" render "$S/lambert-point.json" -o x.exr --spp 0
# Files that are not regular files: each ends at once (never a hang) with exit 2 naming it. The
# `timeout 5` only turns a hang into a failure of this test.
mkfifo fifo.json fifo.exr fifo.obj fifo.glb fifo.binary
mkdir dir.json
envscene envfifo.json fifo.exr
edit objfifo.json "j['objects']=[{'name':'m','type':'mesh','material':'white','file':'fifo.obj'}]"
edit glbfifo.json "j['objects']=[{'name':'m','type':'mesh','material':'white','file':'fifo.glb'}]"
merlscene merlfifo.json fifo.binary 4
expect "scene file is a FIFO" 2 'fifo.json: \(document root\): cannot read the scene file: fifo.json: is a FIFO, expected a regular file' -- timeout 5 "$B" render fifo.json -o x.exr
expect "scene file is a directory" 2 'dir.json: is a directory, expected a regular file' -- timeout 5 "$B" render dir.json -o x.exr
expect "scene file is a device" 2 '/dev/zero: is a character device, expected a regular file' -- timeout 5 "$B" render /dev/zero -o x.exr
expect "environment map is a FIFO" 2 '/environment/file: .*fifo.exr: is a FIFO, expected a regular file' -- timeout 5 "$B" render envfifo.json -o x.exr
expect "OBJ mesh is a FIFO" 2 '/objects/0/file: .*fifo.obj: is a FIFO, expected a regular file' -- timeout 5 "$B" render objfifo.json -o x.exr
expect ".glb mesh is a FIFO" 2 '/objects/0/file: .*fifo.glb: is a FIFO, expected a regular file' -- timeout 5 "$B" render glbfifo.json -o x.exr
expect "measured table is a FIFO" 2 '/materials/white/measured/file: .*fifo.binary: is a FIFO, expected a regular file' -- timeout 5 "$B" render merlfifo.json -o x.exr

# Values that would take rays outside Embree's range or pixels past float (scene/limits.h).
edit farcamera.json "j['camera']['position'][2]=1.9e18"
edit widecamera.json "j['crosscheck_scene']=2; j['camera']={'type':'orthographic','position':[0,2,6],'look_at':[0,0.8,0],'up':[0,1,0],'view_width':1e300}"
python3 -c "import json; j=json.load(open('$S/glass-sphere.json')); [o['interior'].update(ior=1e160) for o in j['objects'] if 'interior' in o]; json.dump(j,open('hugeior.json','w'))"
edit hugeintensity.json "j['lights'][0]['intensity']=[1e308,1,1]"
python3 -c "
import struct
b=open('good.binary','rb').read()
open('huge.binary','wb').write(b[:12]+struct.pack('<d',1e308)+b[20:])"
merlscene merlhuge.json huge.binary 4
expect "camera beyond the engine's range" 2 'farcamera.json: /camera/position/2: got 1.9e\+18, expected a coordinate in \[-1e6, 1e6\]' -- "$B" render farcamera.json -o x.exr
expect "orthographic width beyond the range" 2 '/camera/view_width: got 1e\+300, expected a length in \(0, 1e6\]' -- "$B" render widecamera.json -o x.exr
expect "index of refraction beyond the range" 2 '/interior/ior: got 1e\+160, expected a number in \[1e-3, 1e3\]' -- "$B" render hugeior.json -o x.exr
expect "intensity beyond the range" 2 '/lights/0/intensity/0: got 1e\+308, expected a number in \[0, 1e6\]' -- "$B" render hugeintensity.json -o x.exr
expect "measured table entry beyond the range" 2 '/materials/white/measured/file: .*entry 0 \(channel R, theta_half 0, theta_diff 0, phi_diff 0\) is 1e\+308, expected a finite number <= 1e15' -- "$B" render merlhuge.json -o x.exr

# The cost bound: refused at load, or stopped while tracing, with its pointer; and render --timeout.
lightfield lfcost.json "t.update(u_cells=64, v_cells=64, theta_cells=1, phi_cells=1, radiance=[[1,1,1]]*4096); j['lights'][0]['samples']=256"
python3 -c "
import json; j=json.load(open('$S/glass-sphere.json'))
glass={'transmission':{'color':[1,1,1],'filter':0,'transmit':1,'conserve_energy':False},'mirror':[0.5,0.5,0.5]}
j['materials']={'glass':glass}; j['meta'].pop('tolerance'); j['meta'].pop('references'); j.pop('ambient_light', None)
j['objects']=[{'name':'s%d'%i,'type':'sphere','center':[0,1,0],'radius':1+0.01*i,'material':'glass','interior':{'ior':1.5 if i%2 else 1.4}} for i in range(200)]
j['max_trace_level']=256; json.dump(j,open('nestedglass.json','w'))
j['image']={'width':1024,'height':768}; j['max_trace_level']=12; json.dump(j,open('slowglass.json','w'))
j['max_trace_level']=64; json.dump(j,open('costlyglass.json','w'))"
expect "light field over the cost bound" 2 'lfcost.json: /image: a render of about .* rays .*expected at most 1e\+10' -- "$B" render lfcost.json -o x.exr
expect "supersampling override over the cost bound" 2 '/image: a render of about .* rays \(.* x 256 samples' -- timeout 10 "$B" render costlyglass.json -o x.exr --spp 16
# These two renders run on one thread: each thread takes the same time to reach the per-sample
# bound, or the timeout, so a second one doubles the processor time and ends them no sooner
# (nestedglass: 1.5 CPU s on one thread, 3.8 on two, in the Release build; 13 on two under the
# sanitizers). `timeout` only ends a render that would not stop, with room for a machine shared
# with other work.
expect "recursion over the per-sample bound" 2 'nestedglass.json: /max_trace_level: one camera sample traced more than 1048576 rays' -- timeout 300 "$B" render nestedglass.json -o x.exr --threads 1
expect "render timeout" 1 'render slowglass.json timed out after 1 s \(--timeout\); nothing was written' -- timeout 10 "$B" render slowglass.json -o x.exr --timeout 1 --threads 1
expect "render timeout not a number" 2 '--timeout: got nan, expected a finite number >= 0.001' -- "$B" render slowglass.json -o x.exr --timeout nan
mkdir dir.exr
expect "output is a directory" 1 'dir.exr: cannot replace the file: Is a directory' -- "$B" render "$S/lambert-point.json" -o dir.exr
[ -z "$(ls refs/povray 2>/dev/null)" ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAIL a failed refs run wrote files"; }
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
