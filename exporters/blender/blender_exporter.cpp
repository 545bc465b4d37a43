#include "exporters/blender/blender_exporter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/visit.h"

namespace cc {
namespace {

nlohmann::json arr(const Vec3& v) {
    return {v.x, v.y, v.z};
}
nlohmann::json bl(const Vec3& v) {
    return arr(to_blender(v));
}

double max_channel(const Rgb& c) {
    return std::max({c.r, c.g, c.b});
}

// Anisotropic BSDF parameters for (αx, αy): docs/cycles-facts.md §1.2, for a ≥ 0 αx = r²(1−a),
// αy = r²/(1−a); for a < 0 αx = r²/(1+a), αy = r²(1+a). So r² = √(αx·αy) and
// a = 1 − √(αx/αy) when αx ≤ αy, else a = √(αy/αx) − 1; Cycles clamps a to ±0.99.
std::pair<double, double> roughness_anisotropy(const Glossy& g, const std::string& who) {
    const double r2 = std::sqrt(g.alpha_x * g.alpha_y);
    const double a = g.alpha_x <= g.alpha_y ? 1 - std::sqrt(g.alpha_x / g.alpha_y)
                                            : std::sqrt(g.alpha_y / g.alpha_x) - 1;
    if (std::abs(a) > 0.99) {
        throw UnsupportedFeature(who +
                                 ": an anisotropy ratio alpha_x/alpha_y beyond Cycles' clamp "
                                 "(|anisotropy| <= 0.99, ratio within [1e-4, 1e4])");
    }
    return {std::sqrt(r2), a};
}

class BlenderWriter {
  public:
    BlenderWriter(const Scene& scene, const BlenderExportOptions& options)
        : scene_(scene), options_(options) {}

    nlohmann::json run() {
        refuse_scene_features();
        nlohmann::json out;
        out["format"] = "crosscheck-blender";
        out["exporter_version"] = kBlenderExporterVersion;
        out["image"] = {{"width", scene_.image.width}, {"height", scene_.image.height}};
        out["samples"] = options_.samples;
        out["seed"] = options_.seed;
        out["pixel_filter"] = {
            {"type", options_.filter == BlenderPixelFilter::kBox ? "BOX" : "BLACKMAN_HARRIS"},
            {"width", options_.filter_width}};
        // A mirror needs one Cycles bounce per reflection (max_trace_level − 1); diffuse
        // continuation rays never reach a second NEE (diffuse_bounces 0, docs/cycles-facts.md
        // §2.2).
        const bool mirror = any([](const Material& m) { return m.mirror.has_value(); });
        out["glossy_bounces"] = mirror ? scene_.max_trace_level - 1 : 0;
        out["camera"] = camera();
        nlohmann::json materials = nlohmann::json::array();
        for (const Material& m : scene_.materials) materials.push_back(material(m));
        out["materials"] = materials;
        nlohmann::json objects = nlohmann::json::array();
        for (const Object& o : scene_.objects) objects.push_back(object(o));
        out["objects"] = objects;
        nlohmann::json lights = nlohmann::json::array();
        for (const Light& l : scene_.lights) {
            if (const auto* f = std::get_if<LightFieldLight>(&l.kind)) {
                for (nlohmann::json& lamp : light_field_lamps(l, *f)) lights.push_back(lamp);
            } else {
                lights.push_back(light(l));
            }
        }
        out["lights"] = lights;
        if (scene_.environment) out["environment"] = environment(*scene_.environment);
        return out;
    }

  private:
    template <typename F>
    bool any(F f) const {
        return std::any_of(scene_.materials.begin(), scene_.materials.end(), f);
    }

    void refuse_scene_features() const {
        if (scene_.ambient_light || any([](const Material& m) { return m.ambient.has_value(); })) {
            throw UnsupportedFeature(
                "the ambient term (ambient_light / material ambient): Cycles has no shadow-free "
                "constant light");
        }
        // With an environment hidden from the camera, the background is what camera rays see
        // (the world's Mix by Is Camera Ray), and it lights nothing.
        const bool background_seen_only =
            scene_.environment && !scene_.environment->visible_to_camera;
        if (scene_.background && max_channel(*scene_.background) > 0 && !background_seen_only) {
            throw UnsupportedFeature(
                "a non-black background: Cycles' world colour also lights every surface");
        }
        if (scene_.image.supersampling > 1) {
            throw UnsupportedFeature(
                "image.supersampling > 1: the Blender reference samples pixel centres only");
        }
        const bool mirror = any([](const Material& m) { return m.mirror.has_value(); });
        if (mirror && scene_.max_trace_level > 1 &&
            any([](const Material& m) { return m.glossy.has_value(); })) {
            throw UnsupportedFeature(
                "glossy lobes in a scene with mirror reflections: Cycles' glossy bounces would "
                "add indirect glossy light the local model leaves out");
        }
        if (mirror && std::any_of(scene_.lights.begin(), scene_.lights.end(),
                                  [](const Light& l) { return is_sampled_light(l); })) {
            throw UnsupportedFeature(
                "a rect_area or light_field light in a scene with mirrors: Cycles shows the "
                "emitter in the mirror, the engine does not");
        }
    }

    // The world (render_scene.py environment_world). Cycles' Mapping (POINT) with rotation z = α
    // looks up tex(R_z(α)·d_b) (docs/cycles-facts.md §5.1); the engine looks up R_y(−γ)·d, which is
    // R_z(−γ)·d_b in Blender's frame: α = −γ. MANUAL sampling at resolution W builds a W × W/2
    // importance map, one cell per texel of the 2:1 map (§2); NONE leaves the world to BSDF rays.
    // With mirrors, the rays they reflect (Is Singular Ray) see the map in the camera's job at
    // 1 spp, deterministic like the camera's own view of it, and black in the world's job.
    nlohmann::json environment(const Environment& e) const {
        const Rgb background = scene_.background.value_or(Rgb{});
        nlohmann::json out = {
            {"file", options_.environment_file},
            {"strength", e.strength},
            {"rotation_z_radians", -e.rotation_degrees * std::numbers::pi / 180},
            {"visible_to_camera", e.visible_to_camera},
            {"background", arr({background.r, background.g, background.b})},
            {"sampling", e.sampling == EnvironmentSampling::kImportance ? "MANUAL" : "NONE"},
            {"map_resolution", e.map.width}};
        if (any([](const Material& m) { return m.mirror.has_value(); })) out["mirrors"] = true;
        return out;
    }

    nlohmann::json camera() const {
        if (std::holds_alternative<OrthographicCamera>(scene_.camera)) {
            throw UnsupportedFeature(
                "an orthographic camera (its Blender mapping is not verified: refused)");
        }
        const auto& c = std::get<PerspectiveCamera>(scene_.camera);
        if (scene_.image.height > scene_.image.width) {
            throw UnsupportedFeature(
                "a portrait image (height > width): only landscape and square images are "
                "verified for Blender's horizontal sensor fit");
        }
        // Engine (POV-Ray's mapping): tan of the horizontal half-angle = tan(fov/2) at the image
        // edge, square pixels; Blender with sensor_fit HORIZONTAL and angle = fov is the same
        // (docs/cycles-facts.md §3).
        return {{"position", bl(c.position)},
                {"look_at", bl(c.look_at)},
                {"up", bl(c.up)},
                {"hfov_degrees", c.fov_degrees},
                {"clip_start", 1e-4}};
    }

    nlohmann::json material(const Material& m) const {
        const std::string who = "material " + quoted(m.name);
        if (m.highlight) {
            throw UnsupportedFeature(who +
                                     ": a Phong/Blinn-Phong highlight (Cycles has micro-facet "
                                     "lobes only; use \"glossy\")");
        }
        if (m.transmission) {
            throw UnsupportedFeature(who +
                                     ": transmission (filter/transmit, refraction; Cycles' Glass "
                                     "and Refraction BSDFs are sampled, not POV-Ray's model)");
        }
        if (m.fresnel_mirror) {
            throw UnsupportedFeature(who +
                                     ": a Fresnel mirror (POV-Ray's reflection { min, max "
                                     "fresnel on }; Cycles' Fresnel lobes are sampled)");
        }
        if (m.measured) {
            throw UnsupportedFeature(who +
                                     ": a measured BRDF (Cycles 3.4 has no tabulated BSDF, and "
                                     "the fixed render script reads no table)");
        }
        nlohmann::json out = {{"name", m.name}};
        if (m.mirror) {
            if (m.diffuse || m.glossy) {
                throw UnsupportedFeature(who +
                                         ": a mirror combined with other terms (Cycles picks one "
                                         "closure per continuation ray: noisy at 1 sample)");
            }
            out["mirror"] = arr({m.mirror->r, m.mirror->g, m.mirror->b});
        }
        if (m.diffuse) out["diffuse"] = arr({m.diffuse->r, m.diffuse->g, m.diffuse->b});
        if (m.glossy) {
            const Glossy& g = *m.glossy;
            nlohmann::json lobe = {{"color", arr({g.weight.r, g.weight.g, g.weight.b})}};
            switch (g.model) {
                case GlossyModel::kGgx:
                    lobe["distribution"] = "GGX";
                    break;
                case GlossyModel::kBeckmann:
                    lobe["distribution"] = "BECKMANN";
                    break;
                case GlossyModel::kAshikhminShirley:
                    lobe["distribution"] = "ASHIKHMIN_SHIRLEY";
                    break;
                case GlossyModel::kWard:
                    throw UnsupportedFeature(who + ": Ward's model (Cycles has no Ward BSDF)");
            }
            if (g.tangent) {
                const auto [r, a] = roughness_anisotropy(g, who);
                lobe["roughness"] = r;
                lobe["anisotropy"] = a;
                lobe["tangent"] = bl(*g.tangent);
            } else {
                lobe["roughness"] = g.roughness.value_or(std::sqrt(g.alpha_x));
            }
            out["glossy"] = lobe;
        }
        // A material with no term (a scene variant of error attribution: a loaded scene always
        // has one) reflects nothing: a black Diffuse BSDF, whose contribution is exactly 0.
        if (!m.mirror && !m.diffuse && !m.glossy) out["diffuse"] = arr({0.0, 0.0, 0.0});
        return out;
    }

    nlohmann::json object(const Object& o) const {
        nlohmann::json out = {{"name", o.name}, {"material", o.material}};
        if (const auto* s = std::get_if<Sphere>(&o.shape)) {
            // Cycles point-cloud points are analytic spheres (docs/cycles-facts.md §4.1).
            out["type"] = "sphere";
            out["center"] = bl(s->center);
            out["radius"] = s->radius;
        } else if (std::holds_alternative<Plane>(o.shape)) {
            throw UnsupportedFeature("object " + quoted(o.name) +
                                     ": an infinite plane (Cycles has no infinite primitive; "
                                     "use a mesh)");
        } else {
            const auto& mesh = std::get<TriangleMesh>(o.shape);
            out["type"] = "mesh";
            nlohmann::json p = nlohmann::json::array(), t = nlohmann::json::array();
            for (const Vec3& v : mesh.positions) p.push_back(bl(v));
            for (const auto& tri : mesh.triangles) t.push_back({tri[0], tri[1], tri[2]});
            out["positions"] = p;
            out["triangles"] = t;
            if (!mesh.normals.empty()) {
                nlohmann::json n = nlohmann::json::array();
                for (const Vec3& v : mesh.normals) n.push_back(bl(v));
                out["normals"] = n;
            }
        }
        return out;
    }

    nlohmann::json light(const Light& l) const {
        const std::string who = "light " + quoted(l.name);
        const double s = max_channel(l.intensity);
        const Rgb color = s > 0 ? l.intensity * (1 / s) : Rgb{};
        nlohmann::json out = {{"name", l.name},
                              {"color", arr({color.r, color.g, color.b})},
                              {"cast_shadow", l.shadows}};
        auto inverse_square = [&](const Falloff& f) {
            if (!std::holds_alternative<InverseSquareFalloff>(f)) {
                throw UnsupportedFeature(
                    who +
                    ": a falloff other than inverse_square (Cycles' lights fall off as "
                    "1/d² only; no fade, no constant intensity)");
            }
        };
        std::visit(
            [&](const auto& k) {
                using T = std::decay_t<decltype(k)>;
                if constexpr (std::is_same_v<T, PointLight>) {
                    inverse_square(k.falloff);
                    out["type"] = "POINT";
                    out["position"] = bl(k.position);
                    out["energy"] = blender_point_power(s);
                } else if constexpr (std::is_same_v<T, SpotLight>) {
                    inverse_square(k.falloff);
                    const auto* p = std::get_if<BlenderSpotProfile>(&k.profile);
                    if (!p) {
                        throw UnsupportedFeature(who +
                                                 ": POV-Ray's spot profile (Cycles has its own: "
                                                 "use \"profile\": {\"type\": \"blender\"})");
                    }
                    out["type"] = "SPOT";
                    out["position"] = bl(k.position);
                    out["direction"] = bl(normalize(k.point_at - k.position));
                    out["energy"] = blender_point_power(s);
                    out["spot_size_degrees"] = p->spot_size_degrees;
                    out["spot_blend"] = p->blend;
                } else if constexpr (std::is_same_v<T, DirectionalLight>) {
                    out["type"] = "SUN";
                    out["direction"] = bl(k.direction);
                    out["energy"] = blender_sun_strength(s);
                } else if constexpr (std::is_same_v<T, GridAreaLight>) {
                    throw UnsupportedFeature(who +
                                             ": a POV-Ray grid area light (use rect_area for a "
                                             "physical area light)");
                } else if constexpr (std::is_same_v<T, RectAreaLight>) {
                    area(k, s, out);
                } else if constexpr (std::is_same_v<T, LightFieldLight>) {
                    throw UnsupportedFeature(who +
                                             ": a light field (exported by light_field_lamps)");
                } else {
                    // Every kind is written or refused by name: a new kind does not compile
                    // until it is one or the other.
                    static_assert(!sizeof(T*), "a light kind the Blender exporter does not name");
                }
            },
            l.kind);
        return out;
    }

    // Blender's area light emits along its local −Z with size along X and size_y along Y:
    // X = axis2, Y = axis1 gives −Z = normalize(axis1 × axis2). Power 4π·s for the intensity
    // scale s (radiance π·s/A).
    static void area(const RectAreaLight& k, double s, nlohmann::json& out) {
        out["type"] = "AREA";
        out["position"] = bl(k.center);
        out["x_axis"] = bl(normalize(k.axis2));
        out["y_axis"] = bl(normalize(k.axis1));
        out["size"] = length(k.axis2);
        out["size_y"] = length(k.axis1);
        out["energy"] = blender_area_power(s);
    }

    // A light field whose table is constant over direction in each position cell is the sum of
    // its cells' rect_area lights (scene.h light_field_cell, intensity I_c ⊙ T_c: the engine's
    // arrivals are theirs to the bit, tests/engine/light_field_test.cpp): one AREA lamp per cell
    // that emits, in cell order. A table that varies with direction is refused (no exact Cycles
    // mapping: docs/blender-mapping.md §3, "A light field that varies with direction").
    std::vector<nlohmann::json> light_field_lamps(const Light& l, const LightFieldLight& f) const {
        const std::string who = "light " + quoted(l.name);
        if (varies_with_direction(f.table)) {
            throw UnsupportedFeature(
                who +
                ": a light field whose radiance varies with direction (light_field: Cycles' "
                "lamps emit the same radiance in every direction, and an emitting mesh whose "
                "nodes look the table up changes with its triangulation by up to 7e-4 of the "
                "image sum, docs/blender-mapping.md §3)");
        }
        std::vector<nlohmann::json> lamps;
        const LightFieldTable& t = f.table;
        for (int c = 0; c < t.u_cells * t.v_cells; ++c) {
            const Rgb& T = t.at(c % t.u_cells, c / t.u_cells, 0, 0);
            if (max_channel(T) == 0) continue;
            const Rgb I = light_field_cell_intensity(l.intensity, f) * T;
            const double s = max_channel(I);
            const Rgb color = s > 0 ? I * (1 / s) : Rgb{};
            nlohmann::json out = {{"name", l.name + " cell " + std::to_string(c)},
                                  {"color", arr({color.r, color.g, color.b})},
                                  {"cast_shadow", l.shadows}};
            area(light_field_cell(f, c), s, out);
            lamps.push_back(out);
        }
        return lamps;
    }

    const Scene& scene_;
    BlenderExportOptions options_;
};

}  // namespace

Vec3 to_blender(const Vec3& v) {
    return {v.x, -v.z, v.y};
}

// Cycles point light: I_cycles = P/(4π) W/sr per unit colour, and the Diffuse BSDF is ρ/π, so
// the pixel is ρ/π·P/(4π)·cos/d²; the engine's ρ·I·cos/d² needs P = 4π²·I (docs/cycles-facts.md
// §1.1).
double blender_point_power(double intensity) {
    return 4 * std::numbers::pi * std::numbers::pi * intensity;
}
// Cycles sun: strength S is the irradiance, pixel ρ/π·S·cos; the engine's ρ·E·cos needs S = πE.
double blender_sun_strength(double irradiance) {
    return std::numbers::pi * irradiance;
}
// Cycles area light: radiance P/(4A); the engine's rectangle has radiance π·I/A, so P = 4π·I.
double blender_area_power(double intensity) {
    return 4 * std::numbers::pi * intensity;
}

bool varies_with_direction(const LightFieldTable& t) {
    for (int iv = 0; iv < t.v_cells; ++iv) {
        for (int iu = 0; iu < t.u_cells; ++iu) {
            for (int it = 0; it < t.theta_cells; ++it) {
                for (int ip = 0; ip < t.phi_cells; ++ip) {
                    if (!(t.at(iu, iv, it, ip) == t.at(iu, iv, 0, 0))) return true;
                }
            }
        }
    }
    return false;
}

std::size_t blender_lamps(const Light& light) {
    // Each kind by name: a new kind does not compile until it says how many lamps it takes.
    using N = std::size_t;
    return std::visit(
        Visit{[](const PointLight&) -> N { return 1; }, [](const SpotLight&) -> N { return 1; },
              [](const DirectionalLight&) -> N { return 1; },
              [](const GridAreaLight&) -> N { return 1; },  // refused by light()
              [](const RectAreaLight&) -> N { return 1; },
              [](const LightFieldLight& f) -> N {
                  N n = 0;
                  for (int c = 0; c < f.table.u_cells * f.table.v_cells; ++c) {
                      n += max_channel(f.table.at(c % f.table.u_cells, c / f.table.u_cells, 0, 0)) >
                           0;
                  }
                  return n;
              }},
        light.kind);
}

bool has_sampled_lights(const Scene& scene) {
    return scene.environment || scene.global_illumination ||
           std::any_of(scene.lights.begin(), scene.lights.end(),
                       [](const Light& l) { return is_sampled_light(l); });
}

// What global illumination may have for Cycles. Every light is rendered alone and the images are
// added, so emission, which every job would render, is refused (a world colour is refused for
// every scene, refuse_scene_features). The environment is one more job like a lamp (§2).
void refuse_global_illumination_features(const Scene& scene) {
    if (!scene.global_illumination) return;
    for (const Material& m : scene.materials) {
        if (m.emission) {
            throw UnsupportedFeature("material '" + m.name +
                                     "': emission with global illumination (each light is "
                                     "rendered alone; emission would be counted in every job)");
        }
    }
}

nlohmann::json export_blender(const Scene& scene, const BlenderExportOptions& options) {
    refuse_global_illumination_features(scene);
    nlohmann::json out = BlenderWriter(scene, options).run();
    // Cycles' max_bounces = the scene's bounces, with every type limit and min_light_bounces the
    // same: no Russian roulette (docs/cycles-facts.md §2.2).
    if (scene.global_illumination) {
        out["bounces"] = scene.global_illumination->bounces;
        // Cycles creates a glossy closure after a diffuse bounce only with caustics_reflective
        // (docs/blender-mapping.md §2); with blur_glossy 0 it is the lobe itself.
        if (std::any_of(scene.materials.begin(), scene.materials.end(),
                        [](const Material& m) { return m.glossy.has_value(); })) {
            out["caustics_reflective"] = true;
        }
    }
    return out;
}

}  // namespace cc
