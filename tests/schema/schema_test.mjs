#!/usr/bin/env node
// The JSON Schema agrees with the loader (docs/testing.md, label unit):
// 1. every scene of the repository (every *.json under scenes/, tests/ and examples/ with a
//    "crosscheck_scene" key) is valid under schema/scene.schema.json;
// 2. each class of bad input that is a schema matter (docs/bad-input.md) is refused by both the
//    loader (crosscheck render: exit 2, naming the pointer) and Ajv (naming the same pointer),
//    and values at the edge of each range are accepted by both.
// The inputs are made here from the canonical scenes; none is committed.
// Usage: node schema_test.mjs CROSSCHECK SOURCE_DIR [--schema SCHEMA]
import { execFile, execFileSync } from "node:child_process";
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { promisify } from "node:util";
import { join, relative, resolve } from "node:path";
import { compile, problems, validateFile } from "./validate.mjs";

const [crosscheck, root] = process.argv.slice(2).map((a) => resolve(a));
const schemaArg = process.argv.indexOf("--schema");
const schema = schemaArg > 0 ? process.argv[schemaArg + 1] : join(root, "schema/scene.schema.json");
const start = Date.now();
const validate = compile(schema);
let failed = 0;
const fail = (line) => {
    failed++;
    console.log("FAIL " + line);
};

// ---- 1. the repository's scenes ----
function* jsonFiles(dir) {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
        if (e.name === "node_modules") continue;
        const p = join(dir, e.name);
        if (e.isDirectory()) yield* jsonFiles(p);
        else if (e.name.endsWith(".json")) yield p;
    }
}
const versions = {};
let validated = 0;
for (const top of ["scenes", "tests", "examples"]) {
    for (const file of jsonFiles(join(root, top))) {
        const rel = relative(root, file);
        const text = readFileSync(file, "utf8");
        if (!text.includes('"crosscheck_scene"')) continue;
        const r = validateFile(validate, file);
        if (r.parseError) {
            // The fuzz corpus seeds the loader with malformed input on purpose.
            if (!rel.startsWith("tests/fuzz/corpus/")) fail(`${rel}: not JSON: ${r.parseError}`);
            continue;
        }
        validated++;
        const v = JSON.parse(text).crosscheck_scene;
        versions[v] = (versions[v] ?? 0) + 1;
        for (const p of r.problems) fail(`${rel}: ${p.pointer}: ${p.message}`);
    }
}
const byVersion = Object.entries(versions).map(([v, n]) => `${n} of version ${v}`).join(", ");
console.log(`schema: ${validated} scenes of the repository validated (${byVersion})`);

// ---- 2. bad input refused by both, edge values accepted by both ----
const dir = mkdtempSync(join(tmpdir(), "crosscheck-schema-"));
process.on("exit", () => rmSync(dir, { recursive: true, force: true }));
const scene = (name) => JSON.parse(readFileSync(join(root, "scenes", name + ".json"), "utf8"));
// A canonical scene without its comparison (a changed scene need not match its references),
// drawn small: an accepted case renders in milliseconds.
function plain(name) {
    const j = scene(name);
    j.meta = { description: j.meta.description };
    j.image = { width: 8, height: 6 };
    return j;
}
// An 8 x 4 float EXR for the environment cases (the loader reads the map before the rules the
// cases break): the engine's own render of a background.
const mapScene = { crosscheck_scene: 1, image: { width: 8, height: 4 }, background: [0.5, 0.5, 0.5],
                   camera: scene("lambert-point").camera, lights: [],
                   materials: { m: { diffuse: [1, 1, 1] } },
                   objects: [{ name: "o", type: "sphere", center: [0, -50, 0], radius: 1, material: "m" }] };
writeFileSync(join(dir, "map.json"), JSON.stringify(mapScene));
execFileSync(crosscheck, ["render", "map.json", "-o", "map.exr"], { cwd: dir, stdio: "pipe" });
const withEnvironment = (j, visible) => {
    j.crosscheck_scene = 3;
    j.environment = { file: "map.exr", strength: 1, rotation_degrees: 0, interpolation: "closest",
                      visible_to_camera: visible, sampling: "bsdf", samples: 1, seed: 0 };
    return j;
};
const glossy = { model: "ggx", weight: [0.8, 0.8, 0.8], roughness: 0.3 };
const highlight = { model: "phong", weight: [1, 1, 1], exponent: -1, times_n_dot_l: false };
const gi = { bounces: 1, samples: 1, seed: 0 };

// [class, pointer the loader and Ajv both name, the scene]
const refused = [
    ["wrong type", "/image/width", () => { const j = plain("lambert-point"); j.image.width = "wide"; return j; }],
    ["unknown key", "/lights/0/colour", () => { const j = plain("lambert-point"); j.lights[0].colour = [1, 1, 1]; return j; }],
    ["unknown top-level key", "/lightz", () => { const j = plain("lambert-point"); j.lightz = []; return j; }],
    ["missing key", "/camera/up", () => { const j = plain("lambert-point"); delete j.camera.up; return j; }],
    ["unknown enum value", "/objects/0/type", () => { const j = plain("lambert-point"); j.objects[0].type = "cube"; return j; }],
    ["integer out of range", "/image/width", () => { const j = plain("lambert-point"); j.image.width = 16385; return j; }],
    ["format version 5", "/crosscheck_scene", () => { const j = plain("lambert-point"); j.crosscheck_scene = 5; return j; }],
    ["empty light name", "/lights/0/name", () => { const j = plain("lambert-point"); j.lights[0].name = ""; return j; }],
    ["empty material name", "/materials/", () => { const j = plain("lambert-point"); j.materials[""] = { diffuse: [1, 1, 1] }; return j; }],
    ["material without a term", "/materials/white", () => { const j = plain("lambert-point"); j.materials.white = {}; return j; }],
    ["negative radius", "/objects/0/radius", () => { const j = plain("lambert-point"); j.objects[0].radius = -1; return j; }],
    ["field of view 180", "/camera/fov_degrees", () => { const j = plain("lambert-point"); j.camera.fov_degrees = 180; return j; }],
    ["zero-length up", "/camera/up", () => { const j = plain("lambert-point"); j.camera.up = [0, 0, 0]; return j; }],
    ["negative exponent", "/materials/white/highlight/exponent", () => { const j = plain("lambert-point"); j.materials.white.highlight = highlight; return j; }],
    ["reflectance above 1", "/materials/white/diffuse/2", () => { const j = plain("lambert-point"); j.materials.white.diffuse = [0.8, 0.8, 1.2]; return j; }],
    ["spot falloff 180", "/lights/0/profile/falloff_degrees", () => { const j = plain("lambert-spot"); j.lights[0].profile.falloff_degrees = 180; return j; }],
    ["transform step with two keys", "/objects/0/transform/0", () => { const j = plain("lambert-point"); j.objects[0].transform = [{ scale: 2, translate: [0, 0, 0] }]; return j; }],
    ["light field cells out of range", "/lights/0/table/u_cells", () => { const j = plain("lightfield-panel"); j.lights[0].table.u_cells = 65; return j; }],
    ["light field table negative", "/lights/0/table/radiance/4/2", () => { const j = plain("lightfield-panel"); j.lights[0].table.radiance[4][2] = -0.25; return j; }],
    ["filter out of range", "/materials/glass/transmission/filter", () => { const j = plain("glass-sphere"); j.materials.glass.transmission.filter = 1.2; return j; }],
    // The limits of docs/scene-format.md §1.6.
    ["coordinate beyond 1e6", "/camera/position/2", () => { const j = plain("lambert-point"); j.camera.position[2] = 1.9e18; return j; }],
    ["length beyond 1e6", "/camera/view_width", () => { const j = plain("orthographic-nonsquare"); j.camera.view_width = 1e300; return j; }],
    ["translation beyond 1e6", "/objects/0/transform/0/translate/0", () => { const j = plain("lambert-point"); j.objects[0].transform = [{ translate: [2e6, 0, 0] }]; return j; }],
    ["intensity beyond 1e6", "/lights/0/intensity/0", () => { const j = plain("lambert-point"); j.lights[0].intensity = [1e308, 1, 1]; return j; }],
    ["ior beyond 1e3", "/objects/5/interior/ior", () => { const j = plain("glass-sphere"); j.objects[5].interior.ior = 1e160; return j; }],
    ["ior below 1e-3", "/objects/5/interior/ior", () => { const j = plain("glass-sphere"); j.objects[5].interior.ior = 1e-4; return j; }],
    // Meta.
    ["unknown reference renderer", "/meta/references/1", () => { const j = scene("lambert-point"); j.meta.references = ["povray", "mitsuba"]; return j; }],
    ["tolerance without references", "/meta/references", () => { const j = scene("lambert-point"); delete j.meta.references; return j; }],
    ["empty setting reason", "/meta/setting_reason", () => { const j = scene("lambert-point"); j.meta.setting_reason = ""; return j; }],
    // A key of a later format version.
    ["version 2 key in a version 1 scene", "/materials/glass/transmission", () => { const j = plain("glass-sphere"); j.crosscheck_scene = 1; return j; }],
    ["interior in a version 1 scene", "/objects/0/interior", () => { const j = plain("lambert-point"); j.objects[0].interior = { ior: 1.5 }; return j; }],
    ["environment in a version 2 scene", "/environment", () => { const j = withEnvironment(plain("lambert-point"), false); j.crosscheck_scene = 2; return j; }],
    ["global_illumination in a version 2 scene", "/global_illumination", () => { const j = plain("cornell-box-1"); j.crosscheck_scene = 2; return j; }],
    ["emission in a version 2 scene", "/materials/white/emission", () => { const j = plain("lambert-point"); j.crosscheck_scene = 2; j.materials.white.emission = [1, 1, 1]; return j; }],
    ["light field in a version 3 scene", "/lights/0/type", () => { const j = plain("lightfield-panel"); j.crosscheck_scene = 3; return j; }],
    ["measured in a version 3 scene", "/materials/white/measured", () => { const j = plain("lambert-point"); j.crosscheck_scene = 3; j.materials.white = { measured: { file: "t.binary", lookup: "nearest", weight: [1, 1, 1] } }; return j; }],
    ["measured twin in a version 3 scene", "/meta/measured_twin", () => { const j = scene("blender-ggx-ramp"); j.crosscheck_scene = 3; return j; }],
    // Exclusive keys.
    ["mirror and fresnel_mirror", "/materials/white/fresnel_mirror", () => { const j = plain("lambert-point"); j.crosscheck_scene = 2; j.max_trace_level = 2; j.objects[0].interior = { ior: 1.5 }; Object.assign(j.materials.white, { mirror: [0.5, 0.5, 0.5], fresnel_mirror: { min: [0, 0, 0], max: [1, 1, 1] } }); return j; }],
    ["roughness and alpha_x", "/materials/white/glossy/alpha_x", () => { const j = plain("lambert-point"); j.materials.white.glossy = { ...glossy, alpha_x: 0.1 }; return j; }],
    ["ward with roughness", "/materials/white/glossy/roughness", () => { const j = plain("lambert-point"); j.materials.white.glossy = { ...glossy, model: "ward" }; return j; }],
    ["glossy without roughness or alphas", "/materials/white/glossy/alpha_x", () => { const j = plain("lambert-point"); j.materials.white.glossy = { model: "ggx", weight: [1, 1, 1] }; return j; }],
    ["mesh file and inline positions", "/objects/0/positions", () => { const j = plain("lambert-point"); j.objects = [{ name: "m", type: "mesh", material: "white", file: "meshes/uv-sphere-16x8.obj", positions: [[0, 0, 0], [1, 0, 0], [0, 1, 0]] }]; return j; }],
    // What a scene states against what it uses.
    ["mirror without max_trace_level", "/max_trace_level", () => { const j = plain("lambert-point"); j.materials.white.mirror = [0.5, 0.5, 0.5]; return j; }],
    ["ambient without ambient_light", "/materials/white/ambient", () => { const j = plain("lambert-point"); j.materials.white.ambient = [0.1, 0.1, 0.1]; return j; }],
    ["transmission with an area light", "/lights/0/type", () => { const j = plain("glass-sphere"); j.lights[0] = { name: "a", type: "grid_area", intensity: [1, 1, 1], shadows: true, center: [3, 6, 4], axis1: [1, 0, 0], axis2: [0, 0, 1], samples1: 2, samples2: 2, falloff: { type: "none" } }; return j; }],
    ["emission without global_illumination", "/materials/white/emission", () => { const j = plain("lambert-point"); j.crosscheck_scene = 3; j.materials.white.emission = [1, 1, 1]; return j; }],
    ["highlight with global_illumination", "/materials/white/highlight", () => { const j = plain("cornell-box-1"); j.materials.white.highlight = { ...highlight, exponent: 10 }; return j; }],
    ["ambient_light with global_illumination", "/ambient_light", () => { const j = plain("cornell-box-1"); j.ambient_light = [0.1, 0.1, 0.1]; return j; }],
    ["background where the environment is seen", "/background", () => { const j = withEnvironment(plain("lambert-point"), true); j.background = [0, 0, 0]; return j; }],
    ["transmission with an environment", "/materials/white/transmission", () => { const j = withEnvironment(plain("lambert-point"), false); j.max_trace_level = 2; j.objects[0].interior = { ior: 1.5 }; j.materials.white.transmission = { color: [1, 1, 1], filter: 0, transmit: 0.5, conserve_energy: false }; return j; }],
    ["a light named environment with an environment", "/lights/0/name", () => { const j = withEnvironment(plain("lambert-point"), false); j.lights[0].name = "environment"; return j; }],
    // Pairs no reference renderer makes (docs/coverage.md, "Interacting pairs").
    ["Ward lobe with global_illumination", "/materials/white/glossy/model", () => { const j = plain("cornell-box-1"); j.materials.white.glossy = { model: "ward", weight: [0.3, 0.3, 0.3], alpha_x: 0.2, alpha_y: 0.2, tangent: [1, 0, 0] }; return j; }],
    ["Ashikhmin-Shirley lobe with global_illumination", "/materials/white/glossy/model", () => { const j = plain("cornell-box-1"); j.materials.white.glossy = { model: "ashikhmin_shirley", weight: [0.3, 0.3, 0.3], alpha_x: 0.2, alpha_y: 0.2, tangent: [1, 0, 0] }; return j; }],
    ["grid area light with global_illumination", "/lights/0/type", () => { const j = plain("cornell-box-1"); j.lights[0] = { name: "a", type: "grid_area", intensity: [1, 1, 1], shadows: true, center: [0, 1.9, 0], axis1: [0.5, 0, 0], axis2: [0, 0, 0.5], samples1: 2, samples2: 2, falloff: { type: "none" } }; return j; }],
    ["Phong highlight under an environment", "/materials/white/highlight/model", () => { const j = withEnvironment(plain("lambert-point"), false); j.materials.white.highlight = { ...highlight, exponent: 10 }; return j; }],
    ["Ward lobe under an environment", "/materials/white/glossy/model", () => { const j = withEnvironment(plain("lambert-point"), false); j.materials.white.glossy = { model: "ward", weight: [0.3, 0.3, 0.3], alpha_x: 0.2, alpha_y: 0.2, tangent: [1, 0, 0] }; return j; }],
    ["rect_area light with a mirror", "/lights/1/type", () => { const j = plain("lambert-point"); j.max_trace_level = 2; j.materials.white.mirror = [0.5, 0.5, 0.5]; j.lights.push({ name: "panel", type: "rect_area", intensity: [1, 1, 1], shadows: true, center: [0, 4, 0], axis1: [1, 0, 0], axis2: [0, 0, -1], samples: 1, seed: 0 }); return j; }],
    ["measured twin without a glossy lobe", "/meta/measured_twin", () => { const j = scene("blender-ggx-ramp"); for (const m of Object.values(j.materials)) { delete m.glossy; m.diffuse = [0.5, 0.5, 0.5]; } return j; }],
];
// [what, the scene]: values at the edge of a range, accepted by both.
const accepted = [
    ["coordinates and lengths at 1e6", () => { const j = plain("lambert-point"); j.objects[0] = { ...j.objects[0], center: [0, 1e6, -1e6], radius: 1e6 }; return j; }],
    ["intensity at 1e6, exponent 0", () => { const j = plain("lambert-point"); j.lights[0].intensity = [1e6, 0, 1e6]; j.materials.white.highlight = { ...highlight, exponent: 0 }; return j; }],
    ["ior at 1e-3 and 1e3", () => { const j = plain("glass-sphere"); j.objects[5].interior.ior = 1e-3; j.objects[4].interior = { ior: 1e3 }; return j; }],
    ["spot falloff just below 180", () => { const j = plain("lambert-spot"); j.lights[0].profile.falloff_degrees = 179.9995; return j; }],
    ["glossy with alphas at 1e-4", () => { const j = plain("lambert-point"); j.materials.white.glossy = { model: "ward", weight: [1e6, 1, 1], alpha_x: 1e-4, alpha_y: 1, tangent: [1, 0, 0] }; return j; }],
    ["emission with global_illumination", () => { const j = plain("cornell-box-1"); j.materials.white.emission = [1e6, 0, 0]; return j; }],
    ["mirror with an environment", () => { const j = withEnvironment(plain("lambert-point"), false); j.max_trace_level = 2; j.materials.white.mirror = [0.5, 0.5, 0.5]; return j; }],
    ["environment not seen, with a background", () => { const j = withEnvironment(plain("lambert-point"), false); j.background = [1e6, 0, 0]; return j; }],
    ["a light named environment without an environment", () => { const j = plain("lambert-point"); j.lights[0].name = "environment"; return j; }],
    ["a version 1 scene with every version 1 key", () => { const j = plain("complete-colored"); return j; }],
];

// The loader on every case, eight at a time: each run is mostly process start-up.
const loader = promisify(execFile);
async function loadAll(files) {
    const results = new Array(files.length);
    let next = 0;
    const worker = async () => {
        while (next < files.length) {
            const i = next++;
            try {
                await loader(crosscheck, ["render", files[i], "-o", `${files[i]}.exr`], { cwd: dir });
                results[i] = { status: 0, stderr: "" };
            } catch (e) {
                if (typeof e.code !== "number") throw e;  // the binary could not be run
                results[i] = { status: e.code, stderr: e.stderr };
            }
        }
    };
    await Promise.all(Array.from({ length: 8 }, worker));
    return results;
}
const pointers = (doc) => (validate(doc) ? [] : problems(validate.errors).map((p) => p.pointer));
const cases = [...refused.map(([what, pointer, make, ajvPointer = pointer]) => ({ what, pointer, make, ajvPointer })),
               ...accepted.map(([what, make]) => ({ what, make }))];
cases.forEach((c, i) => {
    c.file = `${c.pointer ? "refused" : "accepted"}-${i}.json`;
    c.doc = c.make();
    writeFileSync(join(dir, c.file), JSON.stringify(c.doc));
});
const runs = await loadAll(cases.map((c) => c.file));
cases.forEach((c, i) => {
    const run = runs[i];
    const found = [...new Set(pointers(c.doc))];
    if (c.pointer) {
        if (run.status !== 2 || !run.stderr.includes(`${c.file}: ${c.pointer}:`)) {
            fail(`${c.what}: the loader exits ${run.status} (expected 2 at ${c.pointer}): ${run.stderr.trim()}`);
        }
        if (!found.includes(c.ajvPointer)) {
            fail(`${c.what}: Ajv ${found.length ? "names " + found.join(", ") : "accepts it"} (expected ${c.ajvPointer})`);
        }
    } else {
        if (run.status !== 0) fail(`${c.what}: the loader exits ${run.status}: ${run.stderr.trim()}`);
        if (found.length) fail(`${c.what}: Ajv refuses it at ${found.join(", ")}`);
    }
});
console.log(`schema: ${refused.length} bad-input classes checked (refused by the loader and Ajv at ` +
            `the same pointer), ${accepted.length} edge cases (accepted by both)`);
console.log(`schema: ${failed ? failed + " failed" : "all passed"} in ${((Date.now() - start) / 1000).toFixed(1)} s`);
process.exit(failed ? 1 : 0);
