#!/usr/bin/python3
"""Sunflow 0.07 (Debian's `sunflow` package) as a renderer under test.

    sunflow-adapter.py DRIVER.jar SCENE.json OUT.exr

Reads a crosscheck scene (docs/scene-format.md), writes the equivalent Sunflow scene (.sc),
renders it with DRIVER.jar (SunflowDriver.java beside this file, compiled by CMake into the build
folder), which writes the linear float EXR with Sunflow's own EXR writer.
Exit status 3 with a one-line reason on stderr declines a scene whose model Sunflow cannot
reproduce (docs/testing-your-renderer.md, the contract). Only Debian's /usr/bin/python3 and its
standard library are used.

Every rule below cites the Sunflow source it rests on (Sunflow 0.07.2, Debian's
libsunflow-java 0.07.2.svn396; the classes named are in org.sunflow, read in the upstream
sources and checked against the jar's bytecode with javap). Sunflow's units are radiometric:

- a surface of reflectance ρd reflects ρd/π times its irradiance (DiffuseShader ->
  ShadingState.diffuse: Σ ⟨N·L⟩·L_i, times diff/π);
- a point light of power P gives radiance P/(4π d²) (PointLight.getSamples);
- a `directional` light (DirectionalSpotlight) gives its radiance R, not attenuated, to the
  points of a cylinder of its radius in front of its source.

The scene's unit is the lecture's: a white Lambert surface facing a light of intensity I at
attenuation 1 reflects I (docs/scene-format.md §1.1). So an inverse-square point light of
intensity I is a Sunflow point light of power 4π²·I, and a directional light a Sunflow
directional light of radiance π·I.

Where Sunflow has a term with a detail it cannot switch off, the adapter renders Sunflow's term
and the comparison shows the difference, which attribution names:
- shadows: every Sunflow light casts them (LightSample.traceShadow for each sample), so a light
  with "shadows": false is shadowed all the same -> "shadows of light ...";
- mirrors: Sunflow's mirror and shiny shaders weight the reflection by Schlick's Fresnel term
  ρm + (1 − ρm)(1 − cos θ)⁵ (MirrorShader.getRadiance) -> "mirror";
- Phong: Sunflow's highlight always has ⟨N·L⟩ (ShadingState.specularPhong), so a highlight with
  "times_n_dot_l": false is rendered with it -> "highlight".
Every other feature Sunflow lacks declines the scene.
"""

import json
import math
import os
import subprocess
import sys


# Why the scene is declined: every feature Sunflow cannot reproduce, each named once and without
# the scene's own names, so that the same feature reads the same in every scene (the conformance
# table, docs/conformance.md, finds a feature's reason as the one its scenes share).
REASONS = []


def decline(reason):
    if reason not in REASONS:
        REASONS.append(reason)
    return ""


# --- vectors and the scene's transforms (docs/scene-format.md §12.5) ---------------------------

def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normalize(a):
    n = math.sqrt(dot(a, a))
    return [a[0] / n, a[1] / n, a[2] / n]


def scale(a, s):
    return [a[0] * s, a[1] * s, a[2] * s]


def matmul(a, b):
    """3×4 affine matrices as rows [[m00 m01 m02 t0], ...]: a after b."""
    out = []
    for i in range(3):
        row = [sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)]
        row.append(sum(a[i][k] * b[k][3] for k in range(3)) + a[i][3])
        out.append(row)
    return out


def step_matrix(step):
    if "translate" in step:
        t = step["translate"]
        return [[1, 0, 0, t[0]], [0, 1, 0, t[1]], [0, 0, 1, t[2]]]
    if "scale" in step:
        s = step["scale"]
        s = [s, s, s] if isinstance(s, (int, float)) else s
        return [[s[0], 0, 0, 0], [0, s[1], 0, 0], [0, 0, s[2], 0]]
    # Rodrigues: cos θ·I + sin θ·[k]× + (1 − cos θ)·k kᵀ
    k = normalize(step["rotate"]["axis"])
    th = math.radians(step["rotate"]["degrees"])
    c, s = math.cos(th), math.sin(th)
    x, y, z = k
    return [[c + (1 - c) * x * x, (1 - c) * x * y - s * z, (1 - c) * x * z + s * y, 0],
            [(1 - c) * y * x + s * z, c + (1 - c) * y * y, (1 - c) * y * z - s * x, 0],
            [(1 - c) * z * x - s * y, (1 - c) * z * y + s * x, c + (1 - c) * z * z, 0]]


def composite(steps):
    m = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
    for step in steps:  # the first step acts first
        m = matmul(step_matrix(step), m)
    return m


def apply_point(m, p):
    return [dot(m[i][:3], p) + m[i][3] for i in range(3)]


def apply_normal(m, n):
    """normalize(M⁻ᵀ n): the cofactor matrix is det·M⁻ᵀ, and its sign keeps the direction."""
    a = [row[:3] for row in m]
    cof = [cross(a[1], a[2]), cross(a[2], a[0]), cross(a[0], a[1])]  # columns of det·A⁻¹ transposed
    det = dot(a[0], cof[0])
    v = [cof[0][0] * n[0] + cof[1][0] * n[1] + cof[2][0] * n[2],
         cof[0][1] * n[0] + cof[1][1] * n[1] + cof[2][1] * n[2],
         cof[0][2] * n[0] + cof[1][2] * n[1] + cof[2][2] * n[2]]
    return normalize(scale(v, 1 if det > 0 else -1))


# --- writing .sc -------------------------------------------------------------------------------

# Sunflow moves every shading point 1e-3 of its units off the surface before it casts shadow and
# reflected rays and measures a light's distance (ShadingState.faceforward: p += bias·N_g,
# bias = max(0.001, 25 ulp)), which changes an inverse-square light by up to 2e-3/d of itself.
# The scene's unit is free (docs/scene-format.md §1.1): one scene unit is UNIT Sunflow units, so
# the offset is 1e-3/UNIT of a scene unit. Lengths are multiplied by UNIT, a point light's power
# by UNIT² (its radiance falls as 1/d²). A smaller offset lets a shadow ray meet its own surface
# again in float arithmetic (shadow acne). Measured on the suite: UNIT 1 puts 85 % of
# physical-shadows-point's pixels over 2 steps (28 at most); UNIT 100 blackens 5 isolated pixels
# of diffuse-ramp on the terminator; UNIT 10 leaves 10 pixels over 2 steps; UNIT 30 passes
# physical-shadows-point, blender-lambert-point, diffuse-ramp and hard-shadows-directional.
UNIT = 30.0


def num(x):
    return repr(float(x))


def length(x):
    return num(x * UNIT)


def point(p):
    return vec(scale(p, UNIT))


def vec(v):
    return " ".join(num(x) for x in v)


def color(c):
    # Without a colour space Sunflow's parser reads linear RGB, but it is stated: "sRGB nonlinear"
    # would be converted to linear (ColorFactory.createColor).
    return '{ "sRGB linear" %s }' % vec(c)


def camera_block(scene):
    cam = scene["camera"]
    if cam["type"] != "perspective":
        return decline("orthographic camera: Sunflow 0.07 has only perspective, thin-lens, spherical and fisheye lenses")
    w, h = scene["image"]["width"], scene["image"]["height"]
    if w < 2 or h < 2:
        return decline("an image 1 pixel wide or high: Sunflow's pinhole lens divides by W - 1 and H - 1")
    # The scene's frame (docs/scene-format.md §6): d forward, r right, u up.
    d = normalize(sub(cam["look_at"], cam["position"]))
    r = normalize(cross(d, cam["up"]))
    u = cross(r, d)
    # PinholeLens.getRay: du = shift.x − au + 2·au·x/(W − 1), dv = shift.y − av + 2·av·y/(H − 1),
    # direction (du, dv, −1) in camera space, au = tan(fov/2), av = au/aspect; the bucket renderer
    # samples x = i + 0.5 and y = H − (j + 0.5) (BucketRenderer.renderBucket). The scene's ray for
    # pixel (i, j) has, on the plane at distance 1, x = a·(2i + 1)/W − a and
    # y = a·H/W − a·(2j + 1)/W, a = tan(fov/2) (§5, §6). Matching the slopes and the offsets:
    #   au = a·(W − 1)/W,  av = a·(H − 1)/W,  aspect = (W − 1)/(H − 1),  shift.x = shift.y = −a/W
    # (Sunflow's field of view spans the W − 1 pixel pitches between the first and the last
    # sample; the half pixel it lacks on each side is the shift).
    a = math.tan(math.radians(cam["fov_degrees"]) / 2)
    fov = math.degrees(2 * math.atan(a * (w - 1) / w))
    aspect = (w - 1) / (h - 1)
    shift = -a / w
    # Camera to world, row-major (Matrix4(float[], true)): columns r, u, −d and the eye.
    p = scale(cam["position"], UNIT)
    rows = [[r[0], u[0], -d[0], p[0]], [r[1], u[1], -d[1], p[1]], [r[2], u[2], -d[2], p[2]],
            [0, 0, 0, 1]]
    matrix = " ".join(vec(row) for row in rows)
    return ("camera {\n  type pinhole\n  transform row %s\n  fov %s\n  aspect %s\n  shift %s %s\n}\n"
            % (matrix, num(fov), num(aspect), num(shift), num(shift)))


def image_block(scene):
    img = scene["image"]
    n = img.get("supersampling", 1)
    # BucketRenderer: aa.min = aa.max = k traces every sample of a 2^k × 2^k grid at the
    # sub-pixel centres (x + (a + 0.5)/2^k, no jitter: "aa.jitter" false), and the box filter
    # (BoxFilter: size 1, weight 1) averages those of the pixel with equal weights: the scene's
    # N × N rays (§5) for N = 2^k.
    k = n.bit_length() - 1
    if n != 1 << k:
        return decline("supersampling %d: Sunflow's sub-pixel grid is 2^k × 2^k" % n)
    return ("image {\n  resolution %d %d\n  aa %d %d\n  samples 1\n  filter box\n  jitter false\n}\n"
            % (img["width"], img["height"], k, k))


def far_source(direction):
    """A directional light's source: 3e7 back along it, beyond every point a ray of the scene
    meets (coordinates are at most 1e6, rays end at 1e7: §1.6, §12.1)."""
    return scale(normalize(direction), -3e7)


def light_block(light):
    kind = light["type"]
    name = light["name"]
    if kind == "point":
        fall = light["falloff"]["type"]
        if fall != "inverse_square":
            return decline("fall-off %s: Sunflow's point light falls off as 1/d² only" % fall)
        power = scale(light["intensity"], 4 * math.pi * math.pi * UNIT * UNIT)
        return "light {\n  type point\n  color %s\n  power 1.0\n  p %s\n}\n" % (color(power), point(light["position"]))
    if kind == "directional":
        # DirectionalSpotlight.getSamples: a point in front of the source plane (t ≥ 0) within
        # `radius` of the axis receives `radiance`, its shadow ray reaching to the source plane.
        # With the source 3e7 away and a radius of 6e7 every point of the scene is inside; a
        # shadow ray ends 3e7 away where the scene's has no end (§10.6): only a plane met beyond
        # 3e7 would tell them apart.
        # Sunflow takes the direction as target − source in float: the target is the origin,
        # 3e7 along it, so that the difference keeps the direction to float precision.
        src = far_source(light["direction"])
        target = [0.0, 0.0, 0.0]
        radiance = scale(light["intensity"], math.pi)
        return ("light {\n  type directional\n  source %s\n  target %s\n  radius %s\n  emit %s\n  intensity 1.0\n}\n"
                % (point(src), point(target), length(6e7), color(radiance)))
    if kind == "spot":
        return decline("spot light: Sunflow has no cone light (its 'directional' light is a beam)")
    if kind == "grid_area":
        return decline("grid_area light: Sunflow has no point-shaded light with POV-Ray's sub-light shadows")
    if kind in ("rect_area", "light_field"):
        return decline("%s light: Sunflow's area lights (meshlight) are visible to camera and mirror rays "
                       "and sampled by its own sequence" % kind)
    return decline("%s light" % kind)


def shader_block(key, material, shader_name):
    for term, why in (("ambient", "Sunflow has no ambient term"),
                      ("glossy", "Sunflow has no micro-facet lobe"),
                      ("measured", "Sunflow has no measured BRDF"),
                      ("transmission", "Sunflow's glass refracts with Fresnel, and POV-Ray's filter and transmit have no equivalent"),
                      ("fresnel_mirror", "Sunflow's mirrors use Schlick's approximation, not Fresnel's law"),
                      ("emission", "emission needs global illumination")):
        if term in material:
            decline("%s: %s" % (term, why))
    diffuse = material.get("diffuse", [0, 0, 0])
    highlight = material.get("highlight")
    mirror = material.get("mirror")
    if highlight is not None:
        if highlight["model"] != "phong":
            decline("Blinn–Phong highlight: Sunflow's only highlight is Phong's (R·V)")
        if mirror is not None:
            decline("a highlight with a mirror: no Sunflow shader has both")
        # ShadingState.specularPhong: spec·(n + 2)/(2π)·Σ ⟨N·L⟩·⟨R_v·L⟩ⁿ·L_i, R_v the mirrored view
        # direction, as the scene's Phong (§11.4). With the radiances above (π·I) it is
        # spec·(n + 2)/2·⟨N·L⟩·cosⁿ·I, so spec = 2·ρs/(n + 2) gives ρs·⟨N·L⟩·cosⁿ·I. "samples 0"
        # turns off its glossy reflection rays (indirect light the scene does not have).
        n = highlight["exponent"]
        spec = scale(highlight["weight"], 2 / (n + 2))
        return ("shader {\n  name %s\n  type phong\n  diff %s\n  spec %s %s\n  samples 0\n}\n"
                % (shader_name, color(diffuse), color(spec), num(n)))
    if mirror is not None:
        if "diffuse" not in material:
            # MirrorShader: color + (1 − color)(1 − cos θ)⁵ times the reflected ray's radiance.
            return "shader {\n  name %s\n  type mirror\n  refl %s\n}\n" % (shader_name, color(mirror))
        # ShinyDiffuseShader: diffuse plus the reflection weighted by Schlick's term of ρd·refl.
        ratios = {m / d for m, d in zip(mirror, diffuse) if d > 0}
        if any(d == 0 and m > 0 for m, d in zip(mirror, diffuse)) or len(ratios) > 1:
            return decline("diffuse with a mirror not a multiple of it: Sunflow's shiny shader reflects ρd·refl")
        refl = ratios.pop() if ratios else 0.0
        return ("shader {\n  name %s\n  type shiny\n  diff %s\n  refl %s\n}\n"
                % (shader_name, color(diffuse), num(refl)))
    return "shader {\n  name %s\n  type diffuse\n  diff %s\n}\n" % (shader_name, color(diffuse))


def read_obj(path):
    """v, vn and triangle or quad faces (docs/scene-format.md §12.4: tinyobjloader splits a quad
    along its shorter diagonal)."""
    positions, normals, pos_out, nrm_out, tris = [], [], [], [], []
    index = {}

    def corner(token):
        parts = token.split("/")
        vi = int(parts[0])
        vi = vi - 1 if vi > 0 else len(positions) + vi
        ni = None
        if len(parts) == 3 and parts[2]:
            ni = int(parts[2])
            ni = ni - 1 if ni > 0 else len(normals) + ni
        key = (vi, ni)
        if key not in index:
            index[key] = len(pos_out)
            pos_out.append(positions[vi])
            nrm_out.append(normals[ni] if ni is not None else None)
        return index[key]

    with open(path) as f:
        for line in f:
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            if words[0] == "v":
                positions.append([float(x) for x in words[1:4]])
            elif words[0] == "vn":
                normals.append([float(x) for x in words[1:4]])
            elif words[0] == "f":
                c = [corner(t) for t in words[1:]]
                if len(c) == 3:
                    tris.append(c)
                elif len(c) == 4:
                    p = [pos_out[i] for i in c]
                    if dot(sub(p[2], p[0]), sub(p[2], p[0])) < dot(sub(p[3], p[1]), sub(p[3], p[1])):
                        tris += [[c[0], c[1], c[2]], [c[0], c[2], c[3]]]
                    else:
                        tris += [[c[0], c[1], c[3]], [c[1], c[2], c[3]]]
                else:
                    decline("an OBJ face of more than 4 corners: the adapter reads triangles and quads")
    smooth = all(n is not None for n in nrm_out)
    return pos_out, tris, nrm_out if smooth else None


def object_block(index, obj, shaders, scene_dir):
    m = composite(obj.get("transform", []))
    shader = shaders[obj["material"]]
    name = obj["name"]
    if obj["type"] == "sphere":
        # The transform is a similarity (§12.2): the radius scales by |det|^(1/3).
        a = [row[:3] for row in m]
        s = abs(dot(a[0], cross(a[1], a[2]))) ** (1 / 3)
        # Sunflow's sphere: the unit sphere under translate(c)·scale(r) (SCParser, Sphere).
        return "object {\n  shader %s\n  type sphere\n  c %s\n  r %s\n}\n" % (
            shader, point(apply_point(m, obj["center"])), length(obj["radius"] * s))
    if obj["type"] == "plane":
        n = normalize(obj["normal"])
        q = apply_point(m, scale(n, obj["offset"]))
        n2 = apply_normal(m, n)
        # Plane: the points p with (p − center)·normal = 0, both sides shaded (faceforward).
        return "object {\n  shader %s\n  type plane\n  p %s\n  n %s\n}\n" % (shader, point(q), vec(n2))
    if "file" in obj:
        path = os.path.join(scene_dir, obj["file"])
        if not path.endswith(".obj"):
            return decline("a .glb mesh file: the adapter reads OBJ mesh files only")
        positions, triangles, normals = read_obj(path)
    else:
        positions, triangles, normals = obj["positions"], obj["triangles"], obj.get("normals")
    positions = [apply_point(m, p) for p in positions]
    if normals is not None:
        normals = [apply_normal(m, n) for n in normals]
    # TriangleMesh: vertex normals are interpolated with the barycentrics and normalised, as the
    # scene's smooth normal (§12.4); "normals none" shades with the geometric normal.
    text = "object {\n  shader %s\n  type generic-mesh\n  name %s\n  points %d\n" % (
        shader, "object%d" % index, len(positions))
    text += "".join("    %s\n" % point(p) for p in positions)
    text += "  triangles %d\n" % len(triangles)
    text += "".join("    %d %d %d\n" % tuple(t) for t in triangles)
    if normals is None:
        text += "  normals none\n"
    else:
        text += "  normals vertex\n" + "".join("    %s\n" % vec(n) for n in normals)
    return text + "  uvs none\n}\n"


def to_sunflow(scene, scene_dir):
    for key, why in (("environment", "Sunflow's image-based light is sampled by its own sequence, not the scene's"),
                     ("global_illumination", "Sunflow's path tracer is sampled by its own sequence, not the scene's")):
        if key in scene:
            decline("%s: %s" % (key, why))
    out = [image_block(scene), camera_block(scene)]
    # LightServer: a mirror ray is traced while its reflection depth (0 for a camera ray) is below
    # depths.reflection; the scene's max_trace_level N traces N − 1 mirror bounces (§9). No
    # diffuse or refracted rays: the local model has no indirect light.
    out.append("trace-depths {\n  diff 0\n  refl %d\n  refr 0\n}\n" % (scene.get("max_trace_level", 1) - 1))
    background = scene.get("background", [0, 0, 0])
    if any(background):
        # Background: a constant shader on the rays that meet nothing (camera and mirror rays).
        out.append("background {\n  color %s\n}\n" % color(background))
    out += [light_block(light) for light in scene["lights"]]
    # Sunflow names are tokens: the materials are numbered, in the order of their first use.
    shaders = {}
    for o in scene["objects"]:
        if o["material"] not in shaders:
            shaders[o["material"]] = "material%d" % len(shaders)
            out.append(shader_block(o["material"], scene["materials"][o["material"]], shaders[o["material"]]))
    out += [object_block(i, o, shaders, scene_dir) for i, o in enumerate(scene["objects"])]
    return "".join(out)


def main():
    if len(sys.argv) != 4:
        print("usage: sunflow-adapter.py DRIVER.jar SCENE.json OUT.exr", file=sys.stderr)
        return 2
    driver, scene_path, out = sys.argv[1:]
    with open(scene_path) as f:
        scene = json.load(f)
    text = to_sunflow(scene, os.path.dirname(os.path.abspath(scene_path)))
    if REASONS:
        print("; ".join(REASONS), file=sys.stderr)
        return 3
    sc = os.path.abspath("scene.sc")
    with open(sc, "w") as f:
        f.write(text)
    # -XX:-UsePerfData: the JVM would otherwise write its performance file under /tmp, which is
    # read-only for a renderer under test. A render here is a fraction of a second: the client
    # compiler alone (-XX:TieredStopAtLevel=1) and the serial collector start and end the JVM for
    # 0.1 CPU s less a run, 0.3 instead of 0.4. Neither changes a pixel: Java's floating point is
    # strict (the same results compiled or interpreted), and the collector moves no value.
    subprocess.run(["java", "-XX:-UsePerfData", "-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC",
                    "-cp", "/usr/share/java/sunflow.jar:" + driver, "SunflowDriver", sc,
                    os.path.abspath(out)], check=True)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except subprocess.CalledProcessError as e:
        print("sunflow-adapter: %s exited with status %d" % (e.cmd[0], e.returncode), file=sys.stderr)
        sys.exit(1)
