// Which scenes three.js can render as the scene states them (docs/scene-format.md), and the
// one-line reason for those it cannot: the adapter exits 3 with it
// (docs/testing-your-renderer.md, the exit status). page.js says how each accepted feature maps.

// The reason three.js cannot render `scene`, or null when it can. `files` maps each mesh file the
// scene names to its bytes (a Buffer).
export function unsupported(scene, files) {
  if (scene.environment) return 'environment lights are not supported: three.js lights a scene from an environment map by prefiltered (PMREM) image-based lighting, not by sampling the map';
  if (scene.global_illumination) return 'global illumination is not supported: three.js renders direct light only';
  for (const l of scene.lights) {
    const where = `light '${l.name}'`;
    switch (l.type) {
      case 'point':
      case 'directional':
        break;
      case 'spot': {
        const p = l.profile;
        if (p.type !== 'povray') return `${where}: Blender's spot profile (smoothstep times cos) is not supported: three.js' spot is smoothstep(cos angle, cos(angle·(1 − penumbra)), cos θ) alone`;
        if (p.tightness !== 0) return `${where}: spot tightness ${p.tightness} is not supported: three.js' spot has no cos^tightness factor`;
        if (!(p.radius_degrees < p.falloff_degrees)) return `${where}: a hard-edged spot (radius = falloff) is not supported: three.js' spot is GLSL smoothstep, undefined for equal edges`;
        if (p.falloff_degrees > 89) return `${where}: a spot cone over 89 degrees is not supported: three.js' spot shadow is a perspective camera of field 2·angle`;
        break;
      }
      case 'grid_area':
        return `${where}: grid area lights are not supported: three.js has no light shaded from its centre with shadows from a grid of sub-lights`;
      case 'rect_area':
        return `${where}: rectangular area lights are not supported: three.js' RectAreaLight is an LTC approximation without shadows`;
      case 'light_field':
        return `${where}: light fields are not supported`;
      default:
        return `${where}: light type '${l.type}' is not supported`;
    }
    if (l.falloff && l.falloff.type === 'povray_fade') return `${where}: POV-Ray's fade fall-off 2/(1 + (d/distance)^power) is not supported: three.js' fall-off is 1/d^decay`;
  }
  for (const [name, m] of Object.entries(scene.materials)) {
    const where = `material '${name}'`;
    if (m.mirror || m.fresnel_mirror) return `${where}: mirrors are not supported: a rasteriser has no reflected rays (three.js' reflections are environment maps)`;
    if (m.transmission) return `${where}: transmission is not supported: three.js has no refracted rays or POV-Ray filter/transmit`;
    if (m.glossy) return `${where}: glossy lobes are not supported: three.js' GGX (MeshStandardMaterial) ties the lobe to a Schlick Fresnel, a multiple-scattering compensation and the diffuse weight, so Cycles' Glossy lobe beside a Lambert term has no equivalent`;
    if (m.measured) return `${where}: measured (MERL) materials are not supported`;
    if (m.emission) return `${where}: emission is not supported (global illumination)`;
    if (m.highlight && m.highlight.model === 'phong') return `${where}: the Phong highlight (R·V)^n is not supported: three.js' MeshPhongMaterial is Blinn–Phong (N·H)^n`;
    if (m.highlight && m.highlight.exponent === 0) return `${where}: a highlight of exponent 0 is not supported: three.js computes pow(N·H, 0), undefined in GLSL where N·H = 0`;
  }
  for (const o of scene.objects) {
    if (o.type !== 'mesh' || !o.file || o.file.toLowerCase().endsWith('.glb')) continue;
    // OBJLoader fans a polygon from its first corner; tinyobjloader splits a quad along its
    // shorter diagonal and larger polygons by ear clipping: the same surface only for triangles.
    const text = files[o.file].toString('utf8');
    for (const line of text.split(/\r\n|\r|\n/)) {
      const t = line.trim().split(/\s+/);
      if (t[0] === 'f' && t.filter(w => !w.startsWith('#')).length > 4) return `object '${o.name}': OBJ polygons of more than 3 corners are not supported: three.js' OBJLoader triangulates them as a fan, tinyobjloader does not`;
    }
  }
  return null;
}
