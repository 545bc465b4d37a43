#!/usr/bin/python3
"""The smallest renderer under test: a skeleton for an adapter (docs/testing-your-renderer.md).

    minimal-adapter.py SCENE.json OUT.exr

It reads the scene JSON (docs/scene-format.md), declines with exit status 3 and a one-line
reason what it cannot render, renders the rest and writes a linear float EXR. Its "renderer" is a
ray caster of inline triangle meshes lit by directional lights, Lambert only, small enough to read
in full: it passes the camera calibration scene (camera-calibration) and declines the others. An
adapter for a real renderer replaces render() by writing the renderer's own scene file and
running it. Only Debian's /usr/bin/python3 and its standard library are used, and OpenImageIO's
oiiotool to write the EXR.
"""

import json
import math
import os
import struct
import subprocess
import sys


def decline(reason):
    """Exit status 3: not supported. The first line of stderr is the reason the report shows."""
    print(reason, file=sys.stderr)
    sys.exit(3)


def check_supported(scene):
    """Everything this renderer cannot reproduce exactly is declined, never approximated. The
    reason names the feature, not the scene's names, so that it reads the same in every scene."""
    if scene["camera"]["type"] != "perspective":
        decline("orthographic camera")
    if scene["image"].get("supersampling", 1) != 1:
        decline("supersampling")
    for key in ("ambient_light", "environment", "global_illumination"):
        if key in scene:
            decline(key)
    for light in scene["lights"]:
        if light["type"] != "directional":
            decline("%s light" % light["type"])
    for material in scene["materials"].values():
        if set(material) != {"diffuse"}:
            decline("a material term other than diffuse")
    for obj in scene["objects"]:
        if obj["type"] != "mesh" or "file" in obj or "normals" in obj or "transform" in obj:
            decline("an object other than an inline flat mesh without a transform")


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normalize(a):
    n = math.sqrt(dot(a, a))
    return [a[0] / n, a[1] / n, a[2] / n]


def hit(triangles, origin, direction, t_min):
    """The nearest triangle crossed at t > t_min (Möller–Trumbore): (t, index), or None."""
    best = None
    for index, (p0, e1, e2, _, _) in enumerate(triangles):
        pv = cross(direction, e2)
        det = dot(e1, pv)
        if abs(det) < 1e-15:
            continue
        tv = sub(origin, p0)
        u = dot(tv, pv) / det
        qv = cross(tv, e1)
        v = dot(direction, qv) / det
        t = dot(e2, qv) / det
        if u >= 0 and v >= 0 and u + v <= 1 and t > t_min and (best is None or t < best[0]):
            best = (t, index)
    return best


def render(scene):
    """The image as rows of [r, g, b], top row first (docs/scene-format.md §5, §6, §11.1)."""
    w, h = scene["image"]["width"], scene["image"]["height"]
    cam = scene["camera"]
    d = normalize(sub(cam["look_at"], cam["position"]))
    r = normalize(cross(d, cam["up"]))
    u = cross(r, d)
    depth = (w / h) / (2 * math.tan(math.radians(cam["fov_degrees"]) / 2))
    triangles = []
    for obj in scene["objects"]:
        rho = scene["materials"][obj["material"]]["diffuse"]
        ps = obj["positions"]
        for a, b, c in obj["triangles"]:
            e1, e2 = sub(ps[b], ps[a]), sub(ps[c], ps[a])
            triangles.append((ps[a], e1, e2, normalize(cross(e1, e2)), rho))
    lights = [(normalize([-x for x in l["direction"]]), l["intensity"], l["shadows"])
              for l in scene["lights"]]
    background = scene.get("background", [0, 0, 0])
    rows = []
    for j in range(h):
        row = []
        for i in range(w):
            x0, y0 = (i + 0.5) / w - 0.5, 0.5 - (j + 0.5) / h  # the pixel's centre
            ray = normalize([d[k] * depth + x0 * (w / h) * r[k] + y0 * u[k] for k in range(3)])
            found = hit(triangles, cam["position"], ray, 1e-4)
            if found is None:
                row.append(background)
                continue
            t, index = found
            _, _, _, n, rho = triangles[index]
            if dot(n, ray) > 0:
                n = [-x for x in n]  # the side facing the viewer
            p = [cam["position"][k] + t * ray[k] for k in range(3)]
            colour = [0.0, 0.0, 0.0]
            for l_dir, intensity, shadows in lights:
                n_dot_l = dot(n, l_dir)
                if n_dot_l < 1e-10 or (shadows and hit(triangles, p, l_dir, 1e-3)):
                    continue
                colour = [colour[k] + rho[k] * n_dot_l * intensity[k] for k in range(3)]
            row.append(colour)
        rows.append(row)
    return rows


def write_exr(path, rows):
    """Linear float: a PFM (rows bottom first) written here, converted by oiiotool."""
    h, w = len(rows), len(rows[0])
    pfm = os.path.abspath("image.pfm")  # the work folder, the only place the adapter may write
    with open(pfm, "wb") as f:
        f.write(b"PF\n%d %d\n-1.0\n" % (w, h))  # -1: little-endian
        for row in reversed(rows):
            f.write(struct.pack("<%df" % (3 * w), *[c for pixel in row for c in pixel]))
    subprocess.run(["oiiotool", pfm, "-d", "float", "-o", path], check=True)


def main():
    if len(sys.argv) != 3:
        print("usage: minimal-adapter.py SCENE.json OUT.exr", file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        scene = json.load(f)
    check_supported(scene)
    write_exr(sys.argv[2], render(scene))
    return 0


if __name__ == "__main__":
    sys.exit(main())
