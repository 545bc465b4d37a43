// The tolerance three.js' Lambert shading is held to, checked on the images of a conformance run
// (conformance.mjs keeps them in OUT/images):
//
//   node examples/renderers/threejs/bound.mjs OUT/images scenes references
//
// Scenes: every canonical scene three.js rendered whose materials have no highlight (the
// scene's property, not a list): Lambert, ambient and camera. Those whose lights cast no
// shadows are checked; those with shadows are measured and listed, not checked (three.js'
// shadow maps, page.js). Writes OUT/bound.json: per scene and reference, the pixels over the
// bound and whether it was checked. Against each of its references, per pixel and channel, with g the reference's local
// variation (the larger one-sided difference to the horizontal neighbours plus the same
// vertically) and s the reference's encoding step, |three.js − reference| ≤ g/16 + 2·s for all
// but 0.1 % of the pixels.
//
// Why: in three.js' shading the arithmetic is float32 (the median difference from the engine's
// image is 6e-8), but the rasteriser (SwiftShader) places vertices on a sub-pixel grid, so the
// interpolated position and normal at a pixel centre are those of a point up to a fraction of
// a pixel away. Measured on lambert-directional rendered at 1x, 2x and 4x its size, the 99th
// percentile of the difference halves as the resolution doubles (4.3e-4, 2.3e-4, 1.2e-4), and
// every pixel but a few stays within g/32. The few (listed): a pixel centre that close to a
// silhouette changes object; and, seen only on spheres' unlit sides, a pixel that shows the
// lit inside of the sphere's far wall through a gap between facets, at a place that moves with
// the tessellation (page.js, kSphereSegments).
import fs from 'node:fs';
import path from 'node:path';
import { EXRLoader } from 'three/addons/loaders/EXRLoader.js';
import { FloatType } from 'three';

const [imagesDir, scenesDir, referencesDir] = process.argv.slice(2);
if (!imagesDir || !scenesDir || !referencesDir) {
  console.error('usage: node bound.mjs IMAGES_DIR SCENES_DIR REFERENCES_DIR');
  process.exit(2);
}

function readExr(file) {
  const loader = new EXRLoader();
  loader.setDataType(FloatType);
  const b = fs.readFileSync(file);
  const t = loader.parse(b.buffer.slice(b.byteOffset, b.byteOffset + b.length));
  return { width: t.width, height: t.height, data: t.data, channels: t.data.length / (t.width * t.height) };
}

const lambert = s => Object.values(s.materials).every(m => !m.highlight);
const shadowless = s => s.lights.every(l => !l.shadows);
const rows = [];

let failures = 0, checked = 0;
for (const file of fs.readdirSync(scenesDir).filter(f => f.endsWith('.json')).sort()) {
  const name = file.replace(/\.json$/, '');
  const image = path.join(imagesDir, `${name}.exr`);
  const scene = JSON.parse(fs.readFileSync(path.join(scenesDir, file), 'utf8'));
  if (!fs.existsSync(image) || !lambert(scene)) continue;
  const checkedScene = shadowless(scene);
  const a = readExr(image);
  for (const renderer of scene.meta.references) {
    const r = readExr(path.join(referencesDir, renderer, `${name}.exr`));
    const step = JSON.parse(fs.readFileSync(path.join(referencesDir, renderer, `${name}.json`), 'utf8')).encoding_step;
    const W = r.width, H = r.height;
    const at = (im, x, y, c) => im.data[im.channels * (y * W + x) + c];
    let overFine = 0; const where = [];
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        let fine = false, worst = 0;
        for (let c = 0; c < 3; c++) {
          const v = at(r, x, y, c);
          const side = (x2, y2) => Math.abs(at(r, x2, y2, c) - v);
          const g = Math.max(side(Math.min(W - 1, x + 1), y), side(Math.max(0, x - 1), y)) +
                    Math.max(side(x, Math.min(H - 1, y + 1)), side(x, Math.max(0, y - 1)));
          const d = Math.abs(at(a, x, y, c) - v);
          if (d > g / 16 + 2 * step) { fine = true; worst = Math.max(worst, d); }
        }
        // EXRLoader returns the bottom row first: the image's pixel is (x, H − 1 − y).
        if (fine && overFine++ < 5) where.push(`(${x}, ${H - 1 - y}) by ${worst.toPrecision(3)}`);
      }
    }
    const percent = 100 * overFine / (W * H);
    const ok = percent <= 0.1;
    if (checkedScene) {
      checked++;
      if (!ok) failures++;
    }
    rows.push({ scene: name, renderer, checked: checkedScene, pixels: W * H, pixels_over: overFine, percent_over: percent, within: ok });
    console.log(`${checkedScene ? (ok ? 'ok  ' : 'FAIL') : 'info'} ${name} vs ${renderer}: ${overFine} of ${W * H} pixels (${percent.toFixed(3)} %, at most 0.1 %) over g/16 + 2 steps${where.length ? ': ' + where.join(', ') : ''}${overFine > 5 ? ', …' : ''}`);
  }
}
fs.writeFileSync(path.join(imagesDir, '..', 'bound.json'), JSON.stringify({
  rule: '|three.js - reference| <= g/16 + 2 steps for all but 0.1 % of the pixels (g: the reference\'s local variation)',
  entries: rows }, null, 1) + '\n');
console.log(`${checked - failures} passed, ${failures} failed`);
process.exit(failures > 0 || checked === 0 ? 1 : 0);
