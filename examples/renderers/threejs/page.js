// The page side of the three.js adapter: builds a three.js scene from a crosscheck scene
// (docs/scene-format.md) that support.mjs has accepted, renders it with WebGLRenderer into a float
// render target and returns the linear float pixels. Loaded by page.html in Chromium (WebGL 2 on
// SwiftShader); server.mjs calls window.crosscheckRender(scene, files).
//
// Conventions, as the pinned three.js (0.187.0, node_modules/three/src) computes them:
// - Units. BRDF_Lambert is diffuseColor · RECIPROCAL_PI (shaders/ShaderChunk/common.glsl.js) and
//   a light's uniform colour is light.color · light.intensity with no factor π
//   (renderers/webgl/WebGLLights.js; three.js has no legacy light mode in this version). A
//   surface of reflectance ρ lit by a light of intensity k at normal incidence is ρ·k/π
//   (RE_Direct_Lambert, lights_lambert_pars_fragment.glsl.js), so a light of the scene's
//   intensity I is a three.js light of colour I and intensity π: candela for point and spot
//   lights, lux for a directional light.
// - Fall-off. getDistanceAttenuation (lights_pars_begin.glsl.js) is 1 / max(d^decay, 0.01) with
//   distance 0 (no cut-off window): decay 2 is the scene's inverse_square for d ≥ 0.1, decay 0
//   is its `none`.
// - Spot. getSpotAttenuation is smoothstep(cos(angle), cos(angle·(1 − penumbra)), cos θ):
//   GLSL's smoothstep is (3 − 2t)·t², in cosine space, as POV-Ray's spot profile with
//   tightness 0 (docs/scene-format.md §10.2): angle = falloff_degrees,
//   penumbra = 1 − radius_degrees / falloff_degrees.
// - Ambient. The scene's ambient term ρa ⊙ Ia is a constant per material: it is the material's
//   `emissive` colour, which three.js adds unlit (totalEmissiveRadiance, meshlambert.glsl.js).
//   three.js' own AmbientLight multiplies the diffuse colour by 1/π and is not used.
// - Blinn–Phong. MeshPhongMaterial's BRDF_BlinnPhong (bsdfs.glsl.js) is
//   F_Schlick(ρs, 1, V·H) · 0.25 · (n/2 + 1)/π · (N·H)^n, times irradiance (N·L)·π·I: it differs
//   from the scene's ρs·(N·H)^n[·(N·L)] by the normalisation (n + 2)/8, by Schlick's Fresnel
//   (ρs + (1 − ρs)(1 − V·H)^5 in place of ρs) and, for times_n_dot_l false, by ⟨N·L⟩. It is the
//   equivalent three.js has, so it is rendered, and the report names the difference.
// - Camera. PerspectiveCamera takes the vertical field of view: 2·atan(tan(hfov/2)·H/W), from the
//   scene's horizontal one (docs/scene-format.md §6). lookAt builds right = d × up as the scene.
// - Pixels. The rasteriser samples each pixel at its centre; supersampling N renders N·W × N·H
//   and averages N×N blocks, the sub-pixel centres of docs/scene-format.md §5. readPixels returns
//   the bottom row first; EXRExporter writes the top row first.
import * as THREE from 'three';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { EXRExporter } from 'three/addons/exporters/EXRExporter.js';

const canvas = document.createElement('canvas');
canvas.width = 1;
canvas.height = 1;
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: false });
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
renderer.toneMapping = THREE.NoToneMapping;
renderer.shadowMap.enabled = true;
// Unfiltered depth comparison: a hard shadow, as the scene's shadow rays give (no PCF blur).
renderer.shadowMap.type = THREE.BasicShadowMap;
renderer.shadowMap.autoUpdate = true;
const gl = renderer.getContext();

const linear = c => new THREE.Color().setRGB(c[0], c[1], c[2], THREE.LinearSRGBColorSpace);
const vec = a => new THREE.Vector3(a[0], a[1], a[2]);

// A sphere is a latitude-longitude mesh (SphereGeometry) of this many segments around and half
// as many rings: its polygon lies within r·(1 − cos(π/300)) = 5.5e-5·r of the sphere (a
// silhouette moved by that), and its normalised interpolated normals are the sphere's radial
// direction through the point of the facet. The suite shows a pixel or two where a ray passes
// between facets (bound.mjs); their places move with the count (256: one on the unlit side of
// the sphere of four scenes; 300: one in diffuse-ramp).
const kSphereSegments = 300;

// The shadow-map side, one texture per light (a cube of six for a point light).
const kShadowMapSize = 2048;

// The composite of an object's transform steps (docs/scene-format.md §12.5): the first step
// acts first.
function compositeTransform(steps) {
  const m = new THREE.Matrix4();
  for (const step of steps || []) {
    const s = new THREE.Matrix4();
    if (step.translate) s.makeTranslation(step.translate[0], step.translate[1], step.translate[2]);
    else if (step.scale !== undefined) {
      const k = typeof step.scale === 'number' ? [step.scale, step.scale, step.scale] : step.scale;
      s.makeScale(k[0], k[1], k[2]);
    } else if (step.rotate) {
      s.makeRotationAxis(vec(step.rotate.axis).normalize(), THREE.MathUtils.degToRad(step.rotate.degrees));
    }
    m.premultiply(s);
  }
  return m;
}

// A triangle soup (non-indexed): each triangle its own three vertices, so that a flat triangle
// carries its geometric normal, and a smooth one its vertex normals (docs/scene-format.md §12.4:
// a triangle whose three normals are equal takes the geometric normal). Smooth triangles are
// wound so that the geometric normal faces the side of their normals: three.js flips the normal
// of a back face (gl_FrontFacing, DoubleSide), where the scene flips it towards the viewer.
function triangleSoup(positions, normals) {
  const count = positions.length / 9;
  const pos = new Float32Array(count * 9);
  const nor = new Float32Array(count * 9);
  const p = [new THREE.Vector3(), new THREE.Vector3(), new THREE.Vector3()];
  const n = [new THREE.Vector3(), new THREE.Vector3(), new THREE.Vector3()];
  const g = new THREE.Vector3(), e = new THREE.Vector3();
  for (let t = 0; t < count; t++) {
    // Positions are float32, as the engine stores mesh vertices; the normal is computed from them.
    for (let k = 0; k < 3; k++) p[k].set(Math.fround(positions[9 * t + 3 * k]), Math.fround(positions[9 * t + 3 * k + 1]), Math.fround(positions[9 * t + 3 * k + 2]));
    g.subVectors(p[1], p[0]).cross(e.subVectors(p[2], p[0]));
    const degenerate = g.lengthSq() === 0;
    g.normalize();
    let order = [0, 1, 2];
    let useGeometric = !normals;
    if (normals) {
      for (let k = 0; k < 3; k++) n[k].set(normals[9 * t + 3 * k], normals[9 * t + 3 * k + 1], normals[9 * t + 3 * k + 2]).normalize();
      if (n[0].equals(n[1]) && n[1].equals(n[2])) useGeometric = true;
      else if (!degenerate && g.dot(e.copy(n[0]).add(n[1]).add(n[2])) < 0) order = [0, 2, 1];
    }
    for (let k = 0; k < 3; k++) {
      const src = order[k];
      pos.set([p[src].x, p[src].y, p[src].z], 9 * t + 3 * k);
      const nn = useGeometric ? g : n[src];
      nor.set([nn.x, nn.y, nn.z], 9 * t + 3 * k);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(nor, 3));
  return geometry;
}

// Flattens an indexed or non-indexed BufferGeometry into per-triangle arrays, after the matrix.
function flatten(geometry, matrix) {
  const g = geometry.index ? geometry.toNonIndexed() : geometry;
  g.applyMatrix4(matrix); // positions by M, normals by M's normal matrix (inverse transpose)
  const position = Array.from(g.getAttribute('position').array);
  const normal = g.getAttribute('normal') ? Array.from(g.getAttribute('normal').array) : null;
  return { position, normal };
}

function base64Bytes(b64) {
  const s = atob(b64);
  const bytes = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
  return bytes;
}

async function meshGeometry(object, files, matrix) {
  if (!object.file) {
    const position = [], normal = object.normals ? [] : null;
    for (const tri of object.triangles) {
      for (const i of tri) {
        position.push(...object.positions[i]);
        if (normal) normal.push(...object.normals[i]);
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(position, 3));
    if (normal) g.setAttribute('normal', new THREE.Float32BufferAttribute(normal, 3));
    const flat = flatten(g, matrix);
    return triangleSoup(flat.position, flat.normal);
  }
  const bytes = base64Bytes(files[object.file]);
  let merged;
  if (object.file.toLowerCase().endsWith('.glb')) {
    const gltf = await new GLTFLoader().parseAsync(bytes.buffer, '');
    const parts = [];
    gltf.scene.traverse(o => { if (o.isMesh) parts.push(flatten(o.geometry, new THREE.Matrix4())); });
    merged = { position: parts.flatMap(p => p.position), normal: parts.every(p => p.normal) ? parts.flatMap(p => p.normal) : null };
  } else {
    // OBJLoader triangulates a polygon as a fan; support.mjs accepts OBJ files of triangles only,
    // where that is tinyobjloader's triangulation too.
    const group = new OBJLoader().parse(new TextDecoder().decode(bytes));
    const parts = [];
    group.traverse(o => { if (o.isMesh) parts.push(flatten(o.geometry, new THREE.Matrix4())); });
    merged = { position: parts.flatMap(p => p.position), normal: parts.every(p => p.normal) ? parts.flatMap(p => p.normal) : null };
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(merged.position, 3));
  if (merged.normal) g.setAttribute('normal', new THREE.Float32BufferAttribute(merged.normal, 3));
  const flat = flatten(g, matrix);
  return triangleSoup(flat.position, flat.normal);
}

// A plane as a finite grid (docs/scene-format.md §12.3): 2·extent wide, centred on the foot of
// the camera's perpendicular, its vertex spacing growing geometrically from there (x = s·sinh(k·u)
// / sinh(k) for uniform u in [−1, 1]), so that cells near the camera are small. A single huge quad
// would interpolate view-space positions of magnitude `extent` in float32, an error of
// extent·6e-8 at every shaded point.
function planeGeometry(normal, offset, camPos, extent, near) {
  const n = normal.clone().normalize();
  const foot = camPos.clone().addScaledVector(n, offset - n.dot(camPos));
  const t1 = new THREE.Vector3().crossVectors(n, Math.abs(n.x) < 0.9 ? new THREE.Vector3(1, 0, 0) : new THREE.Vector3(0, 1, 0)).normalize();
  const t2 = new THREE.Vector3().crossVectors(n, t1);
  const segments = 128;
  // k such that the first cell is about near/4: s·sinh(k/segs·2)/sinh(k) ≈ near/4.
  let k = 1;
  while (k < 60 && extent * Math.sinh(2 * k / segments) / Math.sinh(k) > near / 4) k += 0.5;
  const coord = u => extent * Math.sinh(k * u) / Math.sinh(k);
  const positions = [];
  for (let j = 0; j <= segments; j++) {
    for (let i = 0; i <= segments; i++) {
      const a = coord(-1 + 2 * i / segments), b = coord(-1 + 2 * j / segments);
      positions.push(foot.x + a * t1.x + b * t2.x, foot.y + a * t1.y + b * t2.y, foot.z + a * t1.z + b * t2.z);
    }
  }
  const index = [];
  const at = (i, j) => j * (segments + 1) + i;
  for (let j = 0; j < segments; j++) {
    for (let i = 0; i < segments; i++) index.push(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1));
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  const normals = new Float32Array(positions.length);
  for (let v = 0; v < normals.length; v += 3) normals.set([n.x, n.y, n.z], v);
  g.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
  g.setIndex(index);
  return g;
}

function material(m, ambientLight) {
  const common = { side: THREE.DoubleSide, color: linear(m.diffuse || [0, 0, 0]) };
  // The ambient term ρa ⊙ Ia, unlit and unshadowed.
  if (m.ambient) common.emissive = linear([0, 1, 2].map(i => m.ambient[i] * ambientLight[i]));
  else common.emissive = linear([0, 0, 0]);
  if (m.highlight) {
    return new THREE.MeshPhongMaterial({ ...common, specular: linear(m.highlight.weight), shininess: m.highlight.exponent });
  }
  return new THREE.MeshLambertMaterial(common);
}

// Everything finite in the scene, for the depth range and the shadow cameras.
function bounds(scene, objects) {
  const box = new THREE.Box3();
  for (const o of objects) if (!o.userData.plane) box.expandByObject(o);
  for (const l of scene.lights) if (l.position) box.expandByPoint(vec(l.position));
  box.expandByPoint(vec(scene.camera.position));
  return box;
}

const kPi = Math.PI;

function addLight(root, l, box, objectBox, shadowNear) {
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  let light;
  if (l.type === 'directional') {
    light = new THREE.DirectionalLight(linear(l.intensity), kPi);
    const d = vec(l.direction).normalize();
    // The shadow camera (orthographic, along the light) covers the finite objects' bounding
    // sphere; a plane outside it casts nothing into the map, and a point outside it is lit.
    const casters = objectBox.getBoundingSphere(new THREE.Sphere());
    light.target.position.copy(casters.center);
    light.position.copy(casters.center).addScaledVector(d, -2 * casters.radius);
    if (l.shadows) {
      const c = light.shadow.camera;
      c.left = c.bottom = -casters.radius;
      c.right = c.top = casters.radius;
      c.near = casters.radius * 1e-3;
      c.far = 4 * casters.radius;
      // A texel of the map is 2r/size wide; a receiver is moved along its normal by two texels
      // before the depth comparison (three.js' normalBias), else a curved surface shadows
      // itself in a pattern of texels (acne). The shadow's edge moves by as much.
      light.shadow.normalBias = 2 * (2 * casters.radius / kShadowMapSize);
    }
  } else {
    const decay = l.falloff.type === 'inverse_square' ? 2 : 0;
    if (l.type === 'point') {
      light = new THREE.PointLight(linear(l.intensity), kPi, 0, decay);
    } else {
      const falloff = THREE.MathUtils.degToRad(l.profile.falloff_degrees);
      const radius = THREE.MathUtils.degToRad(l.profile.radius_degrees);
      light = new THREE.SpotLight(linear(l.intensity), kPi, 0, falloff, 1 - radius / falloff, decay);
      light.target.position.copy(vec(l.point_at));
    }
    light.position.copy(vec(l.position));
    if (l.shadows) {
      // The shadow camera reaches past every finite object; a receiver beyond its far plane (a
      // far part of a plane, in a shadow cone that runs to the horizon) is lit.
      light.shadow.camera.near = shadowNear;
      light.shadow.camera.far = 4 * sphere.radius + light.position.distanceTo(sphere.center);
    }
  }
  light.castShadow = l.shadows;
  if (l.shadows) {
    light.shadow.mapSize.set(kShadowMapSize, kShadowMapSize);
    light.shadow.bias = -1e-4;
  }
  root.add(light);
  if (light.target) root.add(light.target);
}

async function build(scene, files) {
  const root = new THREE.Scene();
  const camPos = vec(scene.camera.position);
  const objects = [];
  const materials = {};
  for (const [name, m] of Object.entries(scene.materials)) materials[name] = material(m, scene.ambient_light || [0, 0, 0]);
  const planes = [];
  for (const o of scene.objects) {
    const m = compositeTransform(o.transform);
    let mesh;
    if (o.type === 'sphere') {
      // A similarity: the centre moves as a point, the radius scales by |det|^(1/3).
      const c = vec(o.center).applyMatrix4(m);
      const r = o.radius * Math.cbrt(Math.abs(m.determinant()));
      mesh = new THREE.Mesh(new THREE.SphereGeometry(r, kSphereSegments, kSphereSegments / 2), materials[o.material]);
      mesh.position.copy(c);
    } else if (o.type === 'mesh') {
      mesh = new THREE.Mesh(await meshGeometry(o, files, m), materials[o.material]);
    } else {
      const n = vec(o.normal).normalize();
      const q = n.clone().multiplyScalar(o.offset).applyMatrix4(m);
      const nt = n.clone().applyMatrix3(new THREE.Matrix3().getNormalMatrix(m)).normalize();
      planes.push({ normal: nt, offset: nt.dot(q), material: materials[o.material] });
      continue;
    }
    mesh.castShadow = mesh.receiveShadow = true;
    objects.push(mesh);
    root.add(mesh);
  }
  const box = bounds(scene, objects);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  // Depth range. near: half the distance to the nearest surface along the view (so the near
  // plane clips nothing), far: beyond everything finite; planes extend to `extent`.
  let nearest = Infinity;
  for (const o of objects) {
    const s = new THREE.Box3().setFromObject(o).getBoundingSphere(new THREE.Sphere());
    nearest = Math.min(nearest, Math.max(camPos.distanceTo(s.center) - s.radius, 0));
  }
  for (const p of planes) nearest = Math.min(nearest, Math.abs(p.normal.dot(camPos) - p.offset));
  const reach = camPos.distanceTo(sphere.center) + sphere.radius;
  const extent = 1e5 * reach;
  const near = Math.max(Math.min(nearest, reach) * 0.25, 1e-4 * reach);
  for (const p of planes) {
    const mesh = new THREE.Mesh(planeGeometry(p.normal, p.offset, camPos, extent, near), p.material);
    mesh.userData.plane = true;
    mesh.castShadow = mesh.receiveShadow = true;
    root.add(mesh);
  }
  const shadowNear = 1e-3 * sphere.radius;
  const objectBox = new THREE.Box3();
  for (const o of objects) objectBox.expandByObject(o);
  if (objectBox.isEmpty()) objectBox.copy(box);
  for (const l of scene.lights) addLight(root, l, box, objectBox, shadowNear);

  const W = scene.image.width, H = scene.image.height;
  let camera;
  if (scene.camera.type === 'perspective') {
    const h = THREE.MathUtils.degToRad(scene.camera.fov_degrees);
    const vfov = THREE.MathUtils.radToDeg(2 * Math.atan(Math.tan(h / 2) * H / W));
    camera = new THREE.PerspectiveCamera(vfov, W / H, near, 2 * extent);
  } else {
    const w = scene.camera.view_width / 2, h = w * H / W;
    // Rays start on the image rectangle: nothing behind `position` is seen (near 0).
    camera = new THREE.OrthographicCamera(-w, w, h, -h, 0, 2 * extent);
  }
  camera.position.copy(camPos);
  camera.up.copy(vec(scene.camera.up));
  camera.lookAt(vec(scene.camera.look_at));
  camera.updateMatrixWorld();
  const bg = scene.background || [0, 0, 0];
  return { root, camera, background: bg };
}

function toBase64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

// Renders `scene` (the parsed JSON) with `files` (relative path → base64 bytes of the mesh files)
// and returns { exr: base64 of the EXR file, ms: timings }.
window.crosscheckRender = async (scene, files) => {
  const t0 = performance.now();
  const { root, camera, background } = await build(scene, files);
  const t1 = performance.now();
  const N = scene.image.supersampling || 1;
  const W = scene.image.width, H = scene.image.height;
  const w = W * N, h = H * N;
  const target = new THREE.WebGLRenderTarget(w, h, {
    type: THREE.FloatType, format: THREE.RGBAFormat, minFilter: THREE.NearestFilter,
    magFilter: THREE.NearestFilter, generateMipmaps: false, depthBuffer: true, samples: 0,
  });
  // The background is the clear colour, linear (no colour-space conversion for a linear target).
  renderer.setClearColor(linear(background), 1);
  renderer.setRenderTarget(target);
  renderer.clear();
  renderer.render(root, camera);
  const rgba = new Float32Array(w * h * 4);
  const t2 = performance.now();
  renderer.readRenderTargetPixels(target, 0, 0, w, h, rgba);
  const t3 = performance.now();
  renderer.setRenderTarget(null);
  target.dispose();
  root.traverse(o => { if (o.geometry) o.geometry.dispose(); if (o.shadow && o.shadow.map) o.shadow.map.dispose(); });
  // Box average of N×N blocks (supersampling); alpha is 1.
  const image = new Float32Array(W * H * 4);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      for (let c = 0; c < 3; c++) {
        let sum = 0;
        for (let b = 0; b < N; b++) for (let a = 0; a < N; a++) sum += rgba[4 * ((y * N + b) * w + x * N + a) + c];
        image[4 * (y * W + x) + c] = sum / (N * N);
      }
      image[4 * (y * W + x) + 3] = 1;
    }
  }
  // three.js' EXRExporter writes the rows top first (it reverses readPixels' order), as 32-bit
  // float channels when asked (its default is half), uncompressed.
  const texture = new THREE.DataTexture(image, W, H, THREE.RGBAFormat, THREE.FloatType);
  const exr = await new EXRExporter().parse(texture, { type: THREE.FloatType, compression: 0 });
  const encoded = toBase64(exr);
  const t4 = performance.now();
  return { exr: encoded, ms: { build: t1 - t0, render: t2 - t1, read: t3 - t2, encode: t4 - t3 } };
};

window.crosscheckInfo = () => ({
  renderer: gl.getParameter(gl.getExtension('WEBGL_debug_renderer_info')?.UNMASKED_RENDERER_WEBGL ?? gl.RENDERER),
  colorBufferFloat: !!gl.getExtension('EXT_color_buffer_float'),
  maxTextureSize: gl.getParameter(gl.MAX_TEXTURE_SIZE),
  maxRenderbufferSize: gl.getParameter(gl.MAX_RENDERBUFFER_SIZE),
  three: THREE.REVISION,
});
window.crosscheckReady = true;
