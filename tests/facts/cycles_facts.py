"""The Blender 3.4 Cycles facts of docs/cycles-facts.md that the reference renderer relies on but
no canonical scene shows: one light per light-sampling step (§2.3), so an image with two lamps at
1 spp is, pixel by pixel, twice one lamp's image or twice the other's; and a constant world colour
W lights a diffuse surface of albedo ρ by exactly ρ·W at 0 bounces (§2.2, §2.3).

Run as: blender -b --factory-startup --python-exit-code 1 -P cycles_facts.py -- WORK_DIR
Prints one line per fact; exits 1 (SystemExit) if one does not hold."""
import os
import sys

import bpy

work = sys.argv[sys.argv.index("--") + 1]
os.makedirs(work, exist_ok=True)
W, H = 32, 24


def settings(scene):
    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = 1
    c.seed = 0
    c.use_animated_seed = False
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.max_bounces = c.diffuse_bounces = c.glossy_bounces = 0
    c.transmission_bounces = c.transparent_max_bounces = c.volume_bounces = 0
    c.light_sampling_threshold = 0.0
    c.sample_clamp_direct = c.sample_clamp_indirect = 0.0
    c.caustics_reflective = c.caustics_refractive = False
    c.pixel_filter_type = "BLACKMAN_HARRIS"
    c.filter_width = 0.01
    r = scene.render
    r.resolution_x, r.resolution_y, r.resolution_percentage = W, H, 100
    r.image_settings.file_format = "OPEN_EXR"
    r.image_settings.color_depth = "32"
    r.image_settings.color_mode = "RGB"
    scene.view_settings.view_transform = "Standard"


def render(name, lamps, world=(0.0, 0.0, 0.0)):
    """A diffuse floor (albedo 0.5) seen from above, lit by `lamps` [(position, power)]."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    settings(scene)
    w = bpy.data.worlds.new("world")
    w.use_nodes = False
    w.color = world
    scene.world = w
    cam = bpy.data.cameras.new("camera")
    cam.sensor_fit = "HORIZONTAL"
    cam.angle = 1.0
    cam_object = bpy.data.objects.new("camera", cam)
    cam_object.location = (0.0, 0.0, 5.0)
    scene.collection.objects.link(cam_object)
    scene.camera = cam_object
    mat = bpy.data.materials.new("floor")
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    bsdf = nt.nodes.new("ShaderNodeBsdfDiffuse")
    bsdf.inputs["Color"].default_value = (0.5, 0.5, 0.5, 1.0)
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    nt.links.new(bsdf.outputs[0], out.inputs["Surface"])
    mesh = bpy.data.meshes.new("floor")
    mesh.from_pydata([(-9, -9, 0), (9, -9, 0), (9, 9, 0), (-9, 9, 0)], [], [(0, 1, 2), (0, 2, 3)])
    mesh.materials.append(mat)
    scene.collection.objects.link(bpy.data.objects.new("floor", mesh))
    for i, (position, power) in enumerate(lamps):
        lamp = bpy.data.lights.new("lamp%d" % i, "POINT")
        lamp.energy = power
        lamp.shadow_soft_size = 0.0
        lamp_object = bpy.data.objects.new("lamp%d" % i, lamp)
        lamp_object.location = position
        scene.collection.objects.link(lamp_object)
    path = os.path.join(work, name + ".exr")
    scene.render.filepath = path
    scene.render.use_file_extension = False
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(path)
    pixels = list(image.pixels)  # RGBA floats
    return [pixels[i] for i in range(len(pixels)) if i % 4 != 3]


failed = []


def fact(ok, text):
    print(("ok     " if ok else "FAILED ") + text)
    if not ok:
        failed.append(text)


a = ((-2.0, 0.0, 3.0), 400.0)
b = ((2.0, 1.0, 2.0), 250.0)
both, first, second = render("both", [a, b]), render("first", [a]), render("second", [b])
from_first = from_second = neither = 0
for x, p, q in zip(both, first, second):
    if x == 2 * p and p != q:
        from_first += 1
    elif x == 2 * q and p != q:
        from_second += 1
    elif not (x == 2 * p == 2 * q):
        neither += 1
fact(neither == 0 and from_first > 0 and from_second > 0,
     "two lamps at 1 spp: each value is exactly twice one lamp's (%d from the first, %d from the "
     "second, %d neither)" % (from_first, from_second, neither))

lit = render("world", [], world=(0.2, 0.3, 0.4))
expected = [0.5 * 0.2, 0.5 * 0.3, 0.5 * 0.4] * (W * H)
worst = max(abs(x - e) for x, e in zip(lit, expected))
fact(worst < 1e-6, "a constant world W lights a diffuse floor by ρ·W (largest difference %.2g)" % worst)

if failed:
    raise SystemExit("cycles_facts.py: %d facts do not hold" % len(failed))
