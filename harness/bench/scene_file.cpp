#include "harness/bench/scene_file.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "core/atomic_file.h"

namespace cc {
namespace {

nlohmann::json triple(double x, double y, double z) {
    return nlohmann::json::array({x, y, z});
}
nlohmann::json vec(const Vec3& v) {
    return triple(v.x, v.y, v.z);
}
nlohmann::json rgb(const Rgb& c) {
    return triple(c.r, c.g, c.b);
}

[[noreturn]] void refuse(const std::string& what) {
    throw std::logic_error("write_bench_scene_file: generated scenes hold no " + what);
}

nlohmann::json material(const Material& m) {
    if (m.mirror || m.glossy) refuse("mirror or glossy material");
    nlohmann::json j = nlohmann::json::object();
    if (m.ambient) j["ambient"] = rgb(*m.ambient);
    if (m.diffuse) j["diffuse"] = rgb(*m.diffuse);
    if (m.highlight) {
        const Highlight& h = *m.highlight;
        j["highlight"] = {{"model", h.model == HighlightModel::kPhong ? "phong" : "blinn_phong"},
                          {"weight", rgb(h.weight)},
                          {"exponent", h.exponent},
                          {"times_n_dot_l", h.times_n_dot_l}};
    }
    return j;
}

std::string obj_text(const TriangleMesh& mesh) {
    std::string text;
    char line[160];
    for (const Vec3& p : mesh.positions) {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", double(float(p.x)),
                      double(float(p.y)), double(float(p.z)));
        text += line;
    }
    for (const Vec3& n : mesh.normals) {
        std::snprintf(line, sizeof line, "vn %.17g %.17g %.17g\n", n.x, n.y, n.z);
        text += line;
    }
    const bool smooth = !mesh.normals.empty();
    for (const auto& t : mesh.triangles) {
        if (smooth) {
            std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", t[0] + 1, t[0] + 1,
                          t[1] + 1, t[1] + 1, t[2] + 1, t[2] + 1);
        } else {
            std::snprintf(line, sizeof line, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
        }
        text += line;
    }
    return text;
}

}  // namespace

std::filesystem::path write_bench_scene_file(const Scene& scene, const std::filesystem::path& dir,
                                             const std::string& stem) {
    const auto* camera = std::get_if<PerspectiveCamera>(&scene.camera);
    if (!camera) refuse("orthographic camera");
    if (scene.image.supersampling != 1) refuse("supersampling");
    nlohmann::json doc = {
        {"crosscheck_scene", kSceneFormatVersion},
        {"image", {{"width", scene.image.width}, {"height", scene.image.height}}},
        {"camera",
         {{"type", "perspective"},
          {"position", vec(camera->position)},
          {"look_at", vec(camera->look_at)},
          {"up", vec(camera->up)},
          {"fov_degrees", camera->fov_degrees}}},
    };
    if (scene.ambient_light) doc["ambient_light"] = rgb(*scene.ambient_light);
    if (scene.background) doc["background"] = rgb(*scene.background);
    if (scene.max_trace_level != 1) doc["max_trace_level"] = scene.max_trace_level;
    doc["lights"] = nlohmann::json::array();
    for (const Light& l : scene.lights) {
        const auto* point = std::get_if<PointLight>(&l.kind);
        if (!point || !std::holds_alternative<NoFalloff>(point->falloff)) {
            refuse("light but point lights without falloff");
        }
        doc["lights"].push_back({{"name", l.name},
                                 {"type", "point"},
                                 {"position", vec(point->position)},
                                 {"intensity", rgb(l.intensity)},
                                 {"falloff", {{"type", "none"}}},
                                 {"shadows", l.shadows}});
    }
    doc["materials"] = nlohmann::json::object();
    for (const Material& m : scene.materials) doc["materials"][m.name] = material(m);
    doc["objects"] = nlohmann::json::array();
    for (const Object& o : scene.objects) {
        nlohmann::json j = {{"name", o.name}, {"material", scene.materials.at(o.material).name}};
        if (const auto* s = std::get_if<Sphere>(&o.shape)) {
            j.update({{"type", "sphere"}, {"center", vec(s->center)}, {"radius", s->radius}});
        } else if (const auto* p = std::get_if<Plane>(&o.shape)) {
            j.update({{"type", "plane"}, {"normal", vec(p->normal)}, {"offset", p->offset}});
        } else {
            const std::string obj = stem + "-" + o.name + ".obj";
            write_text_file(dir / obj, obj_text(std::get<TriangleMesh>(o.shape)));
            j.update({{"type", "mesh"}, {"file", obj}});
        }
        doc["objects"].push_back(std::move(j));
    }
    const auto file = dir / (stem + ".json");
    write_text_file(file, doc.dump(2) + "\n");
    return file;
}

}  // namespace cc
