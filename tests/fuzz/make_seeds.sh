#!/usr/bin/env bash
# Writes the binary seed corpora of the fuzzers (tests/fuzz.cmake): glb_corpus/ (binary glTF
# meshes), exr_corpus/ (tiny EXR maps, with oiiotool) and merl_corpus/ (a MERL header and its
# first entries). The OBJ seeds (obj_corpus/) are text, written by hand. Run from anywhere; the
# files are committed, each a few hundred bytes.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$here/glb_corpus" "$here/exr_corpus" "$here/merl_corpus"

python3 - "$here" <<'PY'
import json, struct, sys
here = sys.argv[1]

def glb(doc, bin_):
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    bin_ += b"\0" * (-len(bin_) % 4)
    total = 12 + 8 + len(js) + 8 + len(bin_)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js
            + struct.pack("<I4s", len(bin_), b"BIN\0") + bin_)

pos = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 1, 1, 0.5, 0, 1, 0.25)
nrm = struct.pack("<12f", 0, 0, 1, 0, 0.6, 0.8, 0.6, 0, 0.8, 0, -0.6, 0.8)
idx16 = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
idx8 = struct.pack("<3B", 0, 2, 3) + b"\0"

def doc(views, accessors, primitives):
    return {"asset": {"version": "2.0"}, "buffers": [{"byteLength": sum(v[1] for v in views)}],
            "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n}
                            for o, n in ((sum(w[1] for w in views[:i]), v[1])
                                         for i, v in enumerate(views))],
            "accessors": accessors, "meshes": [{"primitives": primitives}],
            "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}

vec3 = lambda view, n: {"bufferView": view, "componentType": 5126, "type": "VEC3", "count": n}
scalar = lambda view, t, n: {"bufferView": view, "componentType": t, "type": "SCALAR", "count": n}

# Flat, indexed by unsigned short.
open(f"{here}/glb_corpus/flat-ushort.glb", "wb").write(glb(
    doc([("p", 48), ("i", 12)], [vec3(0, 4), scalar(1, 5123, 6)],
        [{"attributes": {"POSITION": 0}, "indices": 1}]), pos + idx16))
# Smooth, two primitives sharing POSITION and NORMAL, one indexed by unsigned byte.
open(f"{here}/glb_corpus/smooth-shared.glb", "wb").write(glb(
    doc([("p", 48), ("n", 48), ("i", 4)], [vec3(0, 4), vec3(1, 4), scalar(2, 5121, 3)],
        [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2},
         {"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "mode": 4,
          "extras": {"note": "[not nested]", "list": [[1, [2]]]}}]), pos + nrm + idx8))
# Unindexed: the first three vertices.
open(f"{here}/glb_corpus/unindexed.glb", "wb").write(glb(
    doc([("p", 36)], [vec3(0, 3)], [{"attributes": {"POSITION": 0}}]), pos[:36]))

# A MERL header (90 90 180) and its first entries: 0, a negative (unmeasured) one, a value.
open(f"{here}/merl_corpus/header.binary", "wb").write(
    struct.pack("<3i", 90, 90, 180) + struct.pack("<6d", 0.0, -1.0, 0.25, 1e3, 0.0, 2.0))
PY

# 2:1 float maps: uncompressed and ZIP, RGB and RGBA; and one of half floats.
oiiotool --pattern constant:color=0.5,0.25,1 4x2 3 -d float --compression none \
    -o "$here/exr_corpus/rgb-float-none.exr"
oiiotool --pattern checker:color1=1,0,0:color2=0,0,1 4x2 4 -d float --compression zip \
    -o "$here/exr_corpus/rgba-float-zip.exr"
oiiotool --pattern constant:color=2,1,0 2x1 3 -d half --compression rle \
    -o "$here/exr_corpus/rgb-half-rle.exr"
