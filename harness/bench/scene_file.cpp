#include "harness/bench/scene_file.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "scene/scene_writer.h"

namespace cc {
namespace {

[[noreturn]] void refuse(const std::string& what) {
    throw std::logic_error("write_bench_scene_file: generated scenes hold no " + what);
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
        std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", double(float(n.x)),
                      double(float(n.y)), double(float(n.z)));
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
    if (!std::holds_alternative<PerspectiveCamera>(scene.camera)) refuse("orthographic camera");
    if (scene.image.supersampling != 1) refuse("supersampling");
    for (const Light& l : scene.lights) {
        const auto* point = std::get_if<PointLight>(&l.kind);
        if (!point || !std::holds_alternative<NoFalloff>(point->falloff)) {
            refuse("light but point lights without falloff");
        }
    }
    for (const Material& m : scene.materials) {
        if (m.mirror || m.glossy || m.measured) refuse("mirror, glossy or measured material");
    }
    // The scene file as scene_writer.h writes it, each mesh an OBJ file beside it instead of
    // inline (its data left out of the document before it is built).
    Scene shell = scene;
    std::vector<std::pair<std::size_t, std::string>> obj_files;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        const auto* mesh = std::get_if<TriangleMesh>(&o.shape);
        if (!mesh) continue;
        obj_files.emplace_back(i, stem + "-" + o.name + ".obj");
        write_text_file(dir / obj_files.back().second, obj_text(*mesh));
        shell.objects[i].shape = TriangleMesh{};
    }
    nlohmann::json doc = scene_json(shell);
    for (const auto& [i, obj] : obj_files) {
        nlohmann::json& j = doc["objects"][i];
        for (const char* inline_key : {"positions", "triangles", "normals"}) j.erase(inline_key);
        j["file"] = obj;
    }
    const auto file = dir / (stem + ".json");
    write_text_file(file, doc.dump(2) + "\n");
    return file;
}

}  // namespace cc
