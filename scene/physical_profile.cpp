#include "scene/physical_profile.h"

#include <cstdio>
#include <set>
#include <variant>

namespace cc {
namespace {

// Overloaded lambdas for std::visit.
template <class... F>
struct Visitor : F... {
    using F::operator()...;
};

std::string quoted(const std::string& name) {
    return "'" + name + "'";
}

// The distance fall-off of a positional emitter: radiant intensity over d² (scene-format §10.5).
void check_falloff(const Falloff& falloff, const std::string& light,
                   std::vector<std::string>& out) {
    if (std::holds_alternative<InverseSquareFalloff>(falloff)) return;
    const char* kind = std::holds_alternative<NoFalloff>(falloff) ? "none" : "povray_fade";
    out.push_back("light " + quoted(light) + ": fall-off " + kind + ", not inverse-square");
}

void check_light(const Light& light, std::vector<std::string>& out) {
    if (!light.shadows) {
        out.push_back("light " + quoted(light.name) +
                      ": casts no shadows (a physical emitter's visibility is not a switch)");
    }
    std::visit(Visitor{
                   [&](const PointLight& p) { check_falloff(p.falloff, light.name, out); },
                   [&](const SpotLight& s) {
                       check_falloff(s.falloff, light.name, out);
                       // Cycles' profile, or POV-Ray's smooth step in cosine without c^tightness:
                       // the cone of three.js's SpotLight (smoothstep(coneCos, penumbraCos, cos))
                       // and of pbrt-v4's spot light.
                       const auto* povray = std::get_if<PovraySpotProfile>(&s.profile);
                       if (povray && povray->tightness != 0) {
                           char t[32];
                           std::snprintf(t, sizeof t, "%g", povray->tightness);
                           out.push_back("light " + quoted(light.name) +
                                         ": POV-Ray spot tightness " + t + ", not 0");
                       }
                   },
                   [](const DirectionalLight&) {},
                   [&](const GridAreaLight&) {
                       out.push_back("light " + quoted(light.name) +
                                     ": grid area light (shaded from its centre, only its shadows "
                                     "spread)");
                   },
                   [](const RectAreaLight&) {},
                   [](const LightFieldLight&) {},
               },
               light.kind);
}

void check_material(const Material& m, std::vector<std::string>& out) {
    if (m.ambient) {
        out.push_back("material " + quoted(m.name) + ": ambient term");
    }
    if (m.highlight && !m.highlight->times_n_dot_l) {
        out.push_back("material " + quoted(m.name) + ": highlight without ⟨N·L⟩");
    }
}

// POV-Ray's interior fade is exp(−(1 − colour)·d/distance), Beer–Lambert, from power 1000 on;
// below, a rational function of d (scene-format §12.6).
void check_interior(const Object& o, std::vector<std::string>& out) {
    if (o.interior && o.interior->fade && o.interior->fade->power < 1000) {
        out.push_back("object " + quoted(o.name) +
                      ": interior fade power below 1000 (not Beer–Lambert)");
    }
}

// A world a physically based renderer has: black, or the radiance that lights the paths under
// global illumination, or with an environment hidden from the camera what camera rays see.
void check_background(const Scene& scene, std::vector<std::string>& out) {
    if (!scene.background || *scene.background == Rgb{0, 0, 0}) return;
    if (scene.global_illumination) return;
    if (scene.environment && !scene.environment->visible_to_camera) return;
    out.push_back("background: a colour rays see that lights no surface");
}

}  // namespace

std::vector<std::string> non_physical_features(const Scene& scene) {
    std::vector<std::string> out;
    for (const Light& light : scene.lights) check_light(light, out);
    std::set<int> used;  // a material no object uses changes no pixel
    for (const Object& o : scene.objects) used.insert(o.material);
    for (int m : used) check_material(scene.materials[m], out);
    for (const Object& o : scene.objects) check_interior(o, out);
    check_background(scene, out);
    return out;
}

}  // namespace cc
