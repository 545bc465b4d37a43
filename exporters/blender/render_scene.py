"""Renders crosscheck's Blender data with Cycles 3.4 (docs/cycles-facts.md).

Run as:  blender -b --factory-startup --python-exit-code 1 -P render_scene.py -- DATA OUT.exr [LIGHT]
   or:   blender -b --factory-startup --python-exit-code 1 -P render_scene.py -- JOBS

DATA is the JSON written by `crosscheck export blender` (Blender frame, +z up, Blender units).
The script only reads values from it: no string from the data is ever evaluated. LIGHT is the
index of the one light to render (Cycles samples one light per sample, so crosscheck renders
each light alone and adds the images); without it the data must have exactly one light. LIGHT
"world" renders the light of the data's environment alone (no lamps; camera rays see black),
"background" what camera rays see of it alone (surfaces black); every lamp job has a black world.

JOBS renders many images in one Blender process: {"format": "crosscheck-blender-jobs",
"jobs": [{"data": DATA, "light": LIGHT, "out": OUT.exr}, ...]}, file names in the current
folder. Before each job Blender is reset to its factory state, so that no state of one job
reaches the next; "crosscheck-blender: job I" is printed as job I starts.
Any error raises, and --python-exit-code 1 turns it into exit status 1.
"""
import json
import math
import os
import sys

import bpy
from mathutils import Matrix, Vector

FORMAT = "crosscheck-blender"
JOBS_FORMAT = "crosscheck-blender-jobs"


def fail(message):
    raise SystemExit("render_scene.py: " + message)


def args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) not in (1, 2, 3):
        fail("usage: -- DATA OUT.exr [LIGHT_INDEX]  or  -- JOBS")
    return argv


def number(v):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        fail("expected a finite number, got %r" % (v,))
    return float(v)


def vec(v):
    if not isinstance(v, list) or len(v) != 3:
        fail("expected 3 numbers, got %r" % (v,))
    return Vector([number(x) for x in v])


def settings(scene, data):
    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = int(data["samples"])
    c.seed = int(data["seed"])
    c.use_animated_seed = False
    c.use_adaptive_sampling = False
    c.use_denoising = False
    glossy = int(data["glossy_bounces"])
    c.max_bounces = glossy
    c.glossy_bounces = glossy
    c.diffuse_bounces = 0
    c.transmission_bounces = 0
    c.transparent_max_bounces = 0
    c.volume_bounces = 0
    # Global illumination: every limit at the scene's bounce count (docs/cycles-facts.md §2.2).
    bounces = int(data.get("bounces", -1))
    if bounces >= 0:
        c.max_bounces = c.diffuse_bounces = c.glossy_bounces = bounces
        c.transmission_bounces = c.transparent_max_bounces = bounces
    c.light_sampling_threshold = 0.0
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.blur_glossy = 0.0
    # A glossy closure after a diffuse bounce is created only with caustics_reflective
    # (svm_closure.h's __CAUSTICS_TRICKS__ test; docs/blender-mapping.md §2): global
    # illumination with glossy lobes needs it, direct light alone is the same either way.
    c.caustics_reflective = bool(data.get("caustics_reflective", False))
    c.caustics_refractive = False
    c.use_guiding = False
    c.use_fast_gi = False
    # docs/cycles-facts.md §2.1 and §2.2: no Russian roulette
    # (min_light_bounces >= max_bounces disables it exactly), the sampler fixed.
    c.min_light_bounces = max(glossy, bounces)
    c.min_transparent_bounces = max(0, bounces)
    c.sampling_pattern = "PROGRESSIVE_MULTI_JITTER"
    c.scrambling_distance = 1.0
    c.auto_scrambling_distance = False
    c.use_layer_samples = "IGNORE"
    c.time_limit = 0.0
    pixel_filter = data["pixel_filter"]
    if pixel_filter["type"] not in ("BLACKMAN_HARRIS", "BOX"):
        fail("unknown pixel filter")
    c.pixel_filter_type = pixel_filter["type"]
    c.filter_width = number(pixel_filter["width"])
    c.film_exposure = 1.0
    r = scene.render
    r.resolution_x = int(data["image"]["width"])
    r.resolution_y = int(data["image"]["height"])
    r.resolution_percentage = 100
    r.use_compositing = False
    r.use_sequencer = False
    r.dither_intensity = 0.0
    r.film_transparent = False
    im = r.image_settings
    im.file_format = "OPEN_EXR"
    im.color_depth = "32"
    im.color_mode = "RGB"
    im.exr_codec = "ZIP"
    v = scene.view_settings
    v.view_transform = "Standard"
    v.look = "None"
    v.exposure = 0.0
    v.gamma = 1.0
    world = bpy.data.worlds.new("black")
    world.use_nodes = False
    world.color = (0.0, 0.0, 0.0)
    scene.world = world


def environment_world(env, job):
    """The environment as Cycles' world (docs/cycles-facts.md §5), split in two so that the lighting
    and what the camera sees are rendered apart:
      "world":      the map lights the scene; camera rays see black.
      "background": camera rays see strength·map (visible_to_camera) or the background colour;
                    every other ray sees black, so surfaces are black.
    The map: Texture Coordinate (Generated, the ray direction for the world) -> Mapping (POINT,
    rotation z; looks up tex(R_z(rz)·d)) -> Environment Texture (equirectangular, Closest:
    piecewise constant per texel) -> Background (strength). The split is a Mix Shader by Light
    Path > Is Camera Ray (factor 1 for camera rays: input 2). With "mirrors" in the environment
    data, rays leaving a sharp mirror (Is Singular Ray) go with the camera rays: in "background"
    they see the map (always the map, even where the camera sees the background colour), in
    "world" black; the world's light reaches surfaces seen in a mirror through the other rays."""
    w = bpy.data.worlds.new("environment")
    w.use_nodes = True
    nt = w.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputWorld")
    tc = nt.nodes.new("ShaderNodeTexCoord")
    mp = nt.nodes.new("ShaderNodeMapping")
    mp.vector_type = "POINT"
    mp.inputs["Rotation"].default_value = (0.0, 0.0, number(env["rotation_z_radians"]))
    tex = nt.nodes.new("ShaderNodeTexEnvironment")
    # A file of the job folder (the current one) only: plain_file_name refuses any path.
    img = bpy.data.images.load(os.path.join(os.getcwd(), plain_file_name(env["file"])),
                               check_existing=False)
    img.colorspace_settings.name = "Linear"  # a float EXR used unconverted
    tex.image = img
    tex.interpolation = "Closest"
    tex.projection = "EQUIRECTANGULAR"
    bg = nt.nodes.new("ShaderNodeBackground")
    bg.inputs["Strength"].default_value = number(env["strength"])
    nt.links.new(tc.outputs["Generated"], mp.inputs["Vector"])
    nt.links.new(mp.outputs["Vector"], tex.inputs["Vector"])
    nt.links.new(tex.outputs["Color"], bg.inputs["Color"])

    def background(color):
        node = nt.nodes.new("ShaderNodeBackground")
        node.inputs["Color"].default_value = tuple(color) + (1.0,)
        node.inputs["Strength"].default_value = 1.0
        return node.outputs["Background"]

    black = background((0.0, 0.0, 0.0))
    lp = nt.nodes.new("ShaderNodeLightPath")
    mix = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(lp.outputs["Is Camera Ray"], mix.inputs["Fac"])
    lit = bg.outputs["Background"]  # what rays other than camera rays see in "world"
    mirrored = black  # what they see in "background"
    if bool(env.get("mirrors", False)):
        singular = nt.nodes.new("ShaderNodeMixShader")
        nt.links.new(lp.outputs["Is Singular Ray"], singular.inputs["Fac"])
        if job == "world":
            nt.links.new(bg.outputs["Background"], singular.inputs[1])
            nt.links.new(black, singular.inputs[2])
            lit = singular.outputs["Shader"]
        else:
            nt.links.new(black, singular.inputs[1])
            nt.links.new(bg.outputs["Background"], singular.inputs[2])
            mirrored = singular.outputs["Shader"]
    if job == "world":
        nt.links.new(lit, mix.inputs[1])
        nt.links.new(black, mix.inputs[2])
        sampling = env["sampling"]
        if sampling not in ("MANUAL", "NONE"):
            fail("unknown world sampling")
    else:
        seen = bg.outputs["Background"] if bool(env["visible_to_camera"]) else background(
            vec(env["background"]))
        nt.links.new(mirrored, mix.inputs[1])
        nt.links.new(seen, mix.inputs[2])
        sampling = "NONE"  # nothing but camera (and mirrored) rays sees it
    nt.links.new(mix.outputs["Shader"], out.inputs["Surface"])
    w.cycles.sampling_method = sampling
    w.cycles.sample_map_resolution = int(env["map_resolution"])
    w.cycles.max_bounces = 1024
    w.cycles.is_caustics_light = False
    return w


def frame(position, forward, up_hint):
    """World matrix whose local -Z is `forward` and local +Y is as close to `up_hint` as can be."""
    f = forward.normalized()
    right = f.cross(up_hint)
    if right.length < 1e-9:
        right = f.cross(Vector((1.0, 0.0, 0.0)) if abs(f.x) < 0.9 else Vector((0.0, 1.0, 0.0)))
    right.normalize()
    up = right.cross(f)
    m = Matrix.Identity(4)
    for i in range(3):
        m[i][0], m[i][1], m[i][2], m[i][3] = right[i], up[i], -f[i], position[i]
    return m


def camera(scene, data):
    cd = bpy.data.cameras.new("camera")
    cd.type = "PERSP"
    cd.sensor_fit = "HORIZONTAL"
    cd.angle = math.radians(number(data["hfov_degrees"]))
    cd.clip_start = number(data["clip_start"])
    cd.clip_end = 1e7
    co = bpy.data.objects.new("camera", cd)
    eye = vec(data["position"])
    co.matrix_world = frame(eye, vec(data["look_at"]) - eye, vec(data["up"]))
    scene.collection.objects.link(co)
    scene.camera = co


def material(index, data):
    mat = bpy.data.materials.new("material%d" % index)
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    closures = []
    if "diffuse" in data:
        d = nt.nodes.new("ShaderNodeBsdfDiffuse")
        d.inputs["Color"].default_value = tuple(vec(data["diffuse"])) + (1.0,)
        d.inputs["Roughness"].default_value = 0.0  # Lambert (roughness > 0 is Oren-Nayar)
        closures.append(d.outputs[0])
    if "glossy" in data:
        g = data["glossy"]
        distribution = g["distribution"]
        if distribution not in ("GGX", "BECKMANN", "ASHIKHMIN_SHIRLEY"):
            fail("unknown glossy distribution")
        if "tangent" in g:
            node = nt.nodes.new("ShaderNodeBsdfAnisotropic")
            node.distribution = distribution
            node.inputs["Anisotropy"].default_value = number(g["anisotropy"])
            node.inputs["Rotation"].default_value = 0.0
            t = nt.nodes.new("ShaderNodeCombineXYZ")
            tv = vec(g["tangent"])
            for i, axis in enumerate("XYZ"):
                t.inputs[axis].default_value = tv[i]
            nt.links.new(t.outputs[0], node.inputs["Tangent"])
        else:
            node = nt.nodes.new("ShaderNodeBsdfGlossy")
            node.distribution = distribution
        node.inputs["Color"].default_value = tuple(vec(g["color"])) + (1.0,)
        node.inputs["Roughness"].default_value = number(g["roughness"])
        closures.append(node.outputs[0])
    if "mirror" in data:
        m = nt.nodes.new("ShaderNodeBsdfGlossy")
        m.distribution = "SHARP"
        m.inputs["Color"].default_value = tuple(vec(data["mirror"])) + (1.0,)
        closures.append(m.outputs[0])
    if not closures:
        fail("a material without closures")
    shader = closures[0]
    for other in closures[1:]:
        add = nt.nodes.new("ShaderNodeAddShader")
        nt.links.new(shader, add.inputs[0])
        nt.links.new(other, add.inputs[1])
        shader = add.outputs[0]
    nt.links.new(shader, out.inputs["Surface"])
    return mat


def no_terminator_offsets(ob):
    ob.cycles.shadow_terminator_offset = 0.0
    ob.cycles.shadow_terminator_geometry_offset = 0.0


def sphere(scene, index, data, mat):
    """An analytic sphere: one vertex turned into a point-cloud point (docs/cycles-facts.md §4.1)."""
    me = bpy.data.meshes.new("sphere%d" % index)
    me.from_pydata([tuple(vec(data["center"]))], [], [])
    ob = bpy.data.objects.new("sphere%d" % index, me)
    ng = bpy.data.node_groups.new("points%d" % index, "GeometryNodeTree")
    ng.inputs.new("NodeSocketGeometry", "Geometry")
    ng.outputs.new("NodeSocketGeometry", "Geometry")
    gi = ng.nodes.new("NodeGroupInput")
    go = ng.nodes.new("NodeGroupOutput")
    mp = ng.nodes.new("GeometryNodeMeshToPoints")
    mp.mode = "VERTICES"
    mp.inputs["Radius"].default_value = number(data["radius"])
    sm = ng.nodes.new("GeometryNodeSetMaterial")
    sm.inputs["Material"].default_value = mat  # Mesh to Points drops the mesh material
    ng.links.new(gi.outputs[0], mp.inputs["Mesh"])
    ng.links.new(mp.outputs["Points"], sm.inputs["Geometry"])
    ng.links.new(sm.outputs["Geometry"], go.inputs[0])
    mod = ob.modifiers.new("points", "NODES")
    mod.node_group = ng
    no_terminator_offsets(ob)
    scene.collection.objects.link(ob)


def mesh(scene, index, data, mat):
    me = bpy.data.meshes.new("mesh%d" % index)
    positions = [tuple(vec(p)) for p in data["positions"]]
    n = len(positions)
    triangles = []
    for t in data["triangles"]:
        if not isinstance(t, list) or len(t) != 3 or not all(
                isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n for i in t):
            fail("bad triangle")
        triangles.append(tuple(t))
    me.from_pydata(positions, [], triangles)
    me.materials.append(mat)
    smooth = "normals" in data
    for p in me.polygons:
        p.use_smooth = smooth
    if smooth:
        normals = [tuple(vec(v).normalized()) for v in data["normals"]]
        if len(normals) != n:
            fail("one normal per position")
        me.use_auto_smooth = True
        me.normals_split_custom_set_from_vertices(normals)
    me.validate(clean_customdata=False)
    ob = bpy.data.objects.new("mesh%d" % index, me)
    no_terminator_offsets(ob)
    scene.collection.objects.link(ob)


def light(scene, data):
    kind = data["type"]
    if kind not in ("POINT", "SPOT", "SUN", "AREA"):
        fail("unknown light type")
    ld = bpy.data.lights.new("light", kind)
    ld.color = tuple(vec(data["color"]))
    ld.energy = number(data["energy"])
    ld.cycles.cast_shadow = bool(data["cast_shadow"])
    ld.use_shadow = bool(data["cast_shadow"])
    if kind in ("POINT", "SPOT"):
        ld.shadow_soft_size = 0.0
    ob = bpy.data.objects.new("light", ld)
    if kind == "POINT":
        ob.location = vec(data["position"])
    elif kind == "SPOT":
        ld.spot_size = math.radians(number(data["spot_size_degrees"]))
        ld.spot_blend = number(data["spot_blend"])
        ob.matrix_world = frame(vec(data["position"]), vec(data["direction"]),
                                Vector((0.0, 0.0, 1.0)))
    elif kind == "SUN":
        ld.angle = 0.0
        ob.matrix_world = frame(Vector((0.0, 0.0, 0.0)), vec(data["direction"]),
                                Vector((0.0, 0.0, 1.0)))
    else:
        ld.shape = "RECTANGLE"
        ld.size = number(data["size"])
        ld.size_y = number(data["size_y"])
        x, y = vec(data["x_axis"]).normalized(), vec(data["y_axis"]).normalized()
        z = x.cross(y)
        m = Matrix.Identity(4)
        p = vec(data["position"])
        for i in range(3):
            m[i][0], m[i][1], m[i][2], m[i][3] = x[i], y[i], z[i], p[i]
        ob.matrix_world = m
        ob.visible_camera = False  # the engine never shows the emitter itself
    scene.collection.objects.link(ob)


def read_json(path):
    with open(path, "r", encoding="utf-8") as f:
        return json.load(f)


def plain_file_name(name):
    if not isinstance(name, str) or not name or "/" in name or name in (".", ".."):
        fail("expected a file name in the current folder, got %r" % (name,))
    return name


def render(data, light_index, out):
    """Renders light `light_index` (None: the data's only light) of `data` into `out`."""
    if data.get("format") != FORMAT:
        fail("not crosscheck Blender data")
    lights = data["lights"]
    env = None
    if light_index in ("world", "background"):
        env = data.get("environment")
        if not isinstance(env, dict):
            fail("an environment job for data without an environment")
        lights = []
    elif light_index is not None:
        if isinstance(light_index, bool) or not isinstance(light_index, int) or not (
                0 <= light_index < len(lights)):
            fail("light index out of range")
        lights = [lights[light_index]]
    elif len(lights) != 1:
        fail("%d lights: pass the index of the one to render" % len(lights))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    settings(scene, data)
    if env is not None:
        scene.world = environment_world(env, light_index)
    camera(scene, data["camera"])
    materials = [material(i, m) for i, m in enumerate(data["materials"])]
    for i, o in enumerate(data["objects"]):
        mat = materials[int(o["material"])]
        if o["type"] == "sphere":
            sphere(scene, i, o, mat)
        elif o["type"] == "mesh":
            mesh(scene, i, o, mat)
        else:
            fail("unknown object type")
    for l in lights:
        light(scene, l)
    scene.render.filepath = out
    scene.render.use_file_extension = False
    bpy.ops.render.render(write_still=True)


def main():
    argv = args()
    if len(argv) == 1:
        jobs = read_json(argv[0])
        if not isinstance(jobs, dict) or jobs.get("format") != JOBS_FORMAT:
            fail("not a crosscheck Blender job list")
        data = {}
        for i, job in enumerate(jobs["jobs"]):
            print("crosscheck-blender: job %d" % i, flush=True)
            name = plain_file_name(job["data"])
            if name not in data:
                data[name] = read_json(name)
            render(data[name], job["light"], plain_file_name(job["out"]))
        return
    light = None
    if len(argv) == 3:
        light = argv[2] if argv[2] in ("world", "background") else int(argv[2])
    render(read_json(argv[0]), light, argv[1])


main()
