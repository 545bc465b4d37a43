#include "scene/scene_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/visit.h"
#include "scene/transform.h"

namespace cc {
namespace {

using json = nlohmann::json;

// Doubles are written by nlohmann's shortest round-trip conversion: read back, they are the
// same bits.
json vec(const Vec3& v) {
    return json::array({v.x, v.y, v.z});
}
json vec(const Rgb& c) {
    return json::array({c.r, c.g, c.b});
}

bool same_bits(const Vec3& a, const Vec3& b) {
    const auto same = [](double x, double y) {
        return x == y && std::signbit(x) == std::signbit(y);
    };
    return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

double ulps(double x, int k) {
    for (; k > 0; --k) x = std::nextafter(x, HUGE_VAL);
    for (; k < 0; ++k) x = std::nextafter(x, -HUGE_VAL);
    return x;
}

// What to write for a unit vector u that the loader normalises, so that it reads back u bit for
// bit: normalising is not idempotent in floating point, so u itself when normalising keeps it,
// else the nearest neighbour of u (up to 3 ulps a component) that normalises to u, else u scaled
// a little (a vector of another length rounds otherwise).
template <class Normalise>
Vec3 unit_preimage(const Vec3& u, Normalise normalise) {
    if (same_bits(normalise(u), u)) return u;
    for (int r = 1; r <= 3; ++r) {
        for (int dx = -r; dx <= r; ++dx) {
            for (int dy = -r; dy <= r; ++dy) {
                for (int dz = -r; dz <= r; ++dz) {
                    if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
                    const Vec3 w{ulps(u.x, dx), ulps(u.y, dy), ulps(u.z, dz)};
                    if (same_bits(normalise(w), u)) return w;
                }
            }
        }
    }
    for (int j = 1; j <= 1024; ++j) {
        for (const double s : {1 + j * 0x1p-24, 1 - j * 0x1p-24}) {
            const Vec3 w = u * s;
            if (same_bits(normalise(w), u)) return w;
        }
    }
    return u;
}

json unit(const Vec3& u) {
    return vec(unit_preimage(u, [](const Vec3& w) { return normalize(w); }));
}

// A mesh normal: the loader applies the object's transform (the identity here) and normalises.
json mesh_normal(const Vec3& u) {
    static const Affine identity = Affine::identity();
    return vec(unit_preimage(u, [](const Vec3& w) { return normalize(identity.normal(w)); }));
}

json camera_json(const Camera& camera) {
    const auto frame = [](const auto& c) {
        return json{{"position", vec(c.position)}, {"look_at", vec(c.look_at)}, {"up", vec(c.up)}};
    };
    return std::visit(Visit{[&](const PerspectiveCamera& c) {
                                json j = frame(c);
                                j["type"] = "perspective";
                                j["fov_degrees"] = c.fov_degrees;
                                return j;
                            },
                            [&](const OrthographicCamera& c) {
                                json j = frame(c);
                                j["type"] = "orthographic";
                                j["view_width"] = c.view_width;
                                return j;
                            }},
                      camera);
}

json falloff_json(const Falloff& falloff) {
    return std::visit(
        Visit{
            [](const NoFalloff&) {
                return json{{"type", "none"}};
            },
            [](const InverseSquareFalloff&) {
                return json{{"type", "inverse_square"}};
            },
            [](const PovrayFade& f) {
                return json{{"type", "povray_fade"}, {"distance", f.distance}, {"power", f.power}};
            }},
        falloff);
}

json profile_json(const SpotProfile& profile) {
    return std::visit(Visit{[](const PovraySpotProfile& p) {
                                return json{{"type", "povray"},
                                            {"radius_degrees", p.radius_degrees},
                                            {"falloff_degrees", p.falloff_degrees},
                                            {"tightness", p.tightness}};
                            },
                            [](const BlenderSpotProfile& p) {
                                return json{{"type", "blender"},
                                            {"spot_size_degrees", p.spot_size_degrees},
                                            {"blend", p.blend}};
                            }},
                      profile);
}

// The keys of a rect_area light, which a light_field light shares.
template <typename T>
json rectangle_json(const char* type, const T& l) {
    return json{{"type", type},          {"center", vec(l.center)}, {"axis1", vec(l.axis1)},
                {"axis2", vec(l.axis2)}, {"samples", l.samples},    {"seed", l.seed}};
}

json light_json(const Light& light) {
    json j =
        std::visit(Visit{[](const PointLight& l) {
                             return json{{"type", "point"},
                                         {"position", vec(l.position)},
                                         {"falloff", falloff_json(l.falloff)}};
                         },
                         [](const SpotLight& l) {
                             return json{{"type", "spot"},
                                         {"position", vec(l.position)},
                                         {"point_at", vec(l.point_at)},
                                         {"falloff", falloff_json(l.falloff)},
                                         {"profile", profile_json(l.profile)}};
                         },
                         [](const DirectionalLight& l) {
                             return json{{"type", "directional"}, {"direction", unit(l.direction)}};
                         },
                         [](const GridAreaLight& l) {
                             return json{{"type", "grid_area"},
                                         {"center", vec(l.center)},
                                         {"axis1", vec(l.axis1)},
                                         {"axis2", vec(l.axis2)},
                                         {"samples1", l.n1},
                                         {"samples2", l.n2},
                                         {"falloff", falloff_json(l.falloff)}};
                         },
                         [](const RectAreaLight& l) { return rectangle_json("rect_area", l); },
                         [](const LightFieldLight& l) {
                             json out = rectangle_json("light_field", l);
                             json radiance = json::array();
                             for (const Rgb& c : l.table.radiance) radiance.push_back(vec(c));
                             out["interpolation"] = "closest";
                             out["table"] = {{"u_cells", l.table.u_cells},
                                             {"v_cells", l.table.v_cells},
                                             {"theta_cells", l.table.theta_cells},
                                             {"phi_cells", l.table.phi_cells},
                                             {"radiance", radiance}};
                             return out;
                         }},
                   light.kind);
    j["name"] = light.name;
    j["intensity"] = vec(light.intensity);
    j["shadows"] = light.shadows;
    return j;
}

const char* glossy_model_name(GlossyModel model) {
    switch (model) {
        case GlossyModel::kGgx:
            return "ggx";
        case GlossyModel::kBeckmann:
            return "beckmann";
        case GlossyModel::kAshikhminShirley:
            return "ashikhmin_shirley";
        case GlossyModel::kWard:
            return "ward";
    }
    return "";
}

// A file the scene names, by its absolute path (a written scene lives in another folder).
std::string absolute_input(const Scene& scene, const std::filesystem::path& file) {
    const std::filesystem::path dir =
        scene.source.has_parent_path() ? scene.source.parent_path() : ".";
    return std::filesystem::weakly_canonical(std::filesystem::absolute(dir / file)).string();
}

json material_json(const Scene& scene, const Material& m) {
    json j = json::object();
    if (m.ambient) j["ambient"] = vec(*m.ambient);
    if (m.diffuse) j["diffuse"] = vec(*m.diffuse);
    if (m.mirror) j["mirror"] = vec(*m.mirror);
    if (const auto& h = m.highlight) {
        j["highlight"] = {{"model", h->model == HighlightModel::kPhong ? "phong" : "blinn_phong"},
                          {"weight", vec(h->weight)},
                          {"exponent", h->exponent},
                          {"times_n_dot_l", h->times_n_dot_l}};
    }
    if (const auto& g = m.glossy) {
        json glossy = {{"model", glossy_model_name(g->model)}, {"weight", vec(g->weight)}};
        if (g->roughness) {
            glossy["roughness"] = *g->roughness;  // α = roughness², as the loader derives it
        } else {
            glossy["alpha_x"] = g->alpha_x;
            glossy["alpha_y"] = g->alpha_y;
            glossy["tangent"] = vec(g->tangent.value_or(Vec3{}));
        }
        j["glossy"] = glossy;
    }
    if (const auto& tr = m.transmission) {
        j["transmission"] = {{"color", vec(tr->color)},
                             {"filter", tr->filter},
                             {"transmit", tr->transmit},
                             {"conserve_energy", tr->conserve_energy}};
    }
    if (const auto& f = m.fresnel_mirror) {
        j["fresnel_mirror"] = {{"min", vec(f->min)}, {"max", vec(f->max)}};
    }
    if (m.emission) j["emission"] = vec(*m.emission);
    if (const auto& me = m.measured) {
        j["measured"] = {{"file", absolute_input(scene, me->file)},
                         {"lookup", measured_lookup_name(me->lookup)},
                         {"weight", vec(me->weight)}};
    }
    return j;
}

json interior_json(const Interior& interior) {
    json j = {{"ior", interior.ior}};
    if (const auto& f = interior.fade) {
        j["fade"] = {{"distance", f->distance}, {"power", f->power}, {"color", vec(f->color)}};
    }
    return j;
}

json shape_json(const Object& o) {
    return std::visit(
        Visit{[](const Sphere& s) {
                  return json{{"type", "sphere"}, {"center", vec(s.center)}, {"radius", s.radius}};
              },
              [](const Plane& p) {
                  return json{{"type", "plane"}, {"normal", unit(p.normal)}, {"offset", p.offset}};
              },
              [](const TriangleMesh& mesh) {
                  json positions = json::array(), triangles = json::array();
                  for (const Vec3& p : mesh.positions) positions.push_back(vec(p));
                  for (const auto& t : mesh.triangles) triangles.push_back(t);
                  json j = {{"type", "mesh"}, {"positions", positions}, {"triangles", triangles}};
                  if (!mesh.normals.empty()) {
                      json normals = json::array();
                      for (const Vec3& n : mesh.normals) normals.push_back(mesh_normal(n));
                      j["normals"] = normals;
                  }
                  return j;
              }},
        o.shape);
}

json meta_json(const SceneMeta& meta) {
    json j = {{"description", meta.description}};
    if (const auto& t = meta.tolerance) {
        j["tolerance"] = {{"fail_steps", t->fail_steps},
                          {"fail_percent", t->fail_percent},
                          {"hard_fail", t->hard_fail},
                          {"reason", t->reason}};
        j["references"] = meta.references;
    }
    if (meta.measured_twin) {
        j["measured_twin"] = {{"lookup", measured_lookup_name(*meta.measured_twin)}};
    }
    if (!meta.setting_reason.empty()) j["setting_reason"] = meta.setting_reason;
    return j;
}

}  // namespace

json scene_json(const Scene& scene) {
    json j = {{"crosscheck_scene", kSceneFormatVersion},
              {"meta", meta_json(scene.meta)},
              {"image",
               {{"width", scene.image.width},
                {"height", scene.image.height},
                {"supersampling", scene.image.supersampling}}},
              {"camera", camera_json(scene.camera)},
              {"max_trace_level", scene.max_trace_level},
              {"lights", json::array()},
              {"materials", json::object()},
              {"objects", json::array()}};
    if (scene.ambient_light) j["ambient_light"] = vec(*scene.ambient_light);
    if (scene.background) j["background"] = vec(*scene.background);
    if (const auto& e = scene.environment) {
        j["environment"] = {
            {"file", absolute_input(scene, e->file)},
            {"strength", e->strength},
            {"rotation_degrees", e->rotation_degrees},
            {"interpolation", "closest"},
            {"visible_to_camera", e->visible_to_camera},
            {"sampling", e->sampling == EnvironmentSampling::kImportance ? "importance" : "bsdf"},
            {"samples", e->samples},
            {"seed", e->seed}};
    }
    if (const auto& g = scene.global_illumination) {
        j["global_illumination"] = {
            {"bounces", g->bounces}, {"samples", g->samples}, {"seed", g->seed}};
    }
    for (const Light& l : scene.lights) j["lights"].push_back(light_json(l));
    for (const Material& m : scene.materials) j["materials"][m.name] = material_json(scene, m);
    for (const Object& o : scene.objects) {
        json obj = shape_json(o);
        obj["name"] = o.name;
        obj["material"] = scene.materials.at(static_cast<std::size_t>(o.material)).name;
        if (o.interior) obj["interior"] = interior_json(*o.interior);
        j["objects"].push_back(obj);
    }
    return j;
}

std::string write_scene_text(const Scene& scene) {
    return scene_json(scene).dump(1) + "\n";
}

void write_scene(const Scene& scene, const std::filesystem::path& file) {
    write_text_file(file, write_scene_text(scene));
}

}  // namespace cc
