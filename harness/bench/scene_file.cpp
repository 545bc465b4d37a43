#include "harness/bench/scene_file.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "scene/glb_mesh.h"
#include "scene/scene_writer.h"

namespace cc {
namespace {

[[noreturn]] void refuse(const std::string& what) {
    throw std::logic_error("write_bench_scene_file: generated scenes hold no " + what);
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
    // The scene file as scene_writer.h writes it, each mesh a binary glTF file beside it instead
    // of inline (its data left out of the document before it is built).
    Scene shell = scene;
    std::vector<std::pair<std::size_t, std::string>> mesh_files;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        const auto* mesh = std::get_if<TriangleMesh>(&o.shape);
        if (!mesh) continue;
        mesh_files.emplace_back(i, stem + "-" + o.name + ".glb");
        write_text_file(dir / mesh_files.back().second, glb_mesh_bytes(*mesh));
        shell.objects[i].shape = TriangleMesh{};
    }
    nlohmann::json doc = scene_json(shell);
    for (const auto& [i, mesh_file] : mesh_files) {
        nlohmann::json& j = doc["objects"][i];
        for (const char* inline_key : {"positions", "triangles", "normals"}) j.erase(inline_key);
        j["file"] = mesh_file;
    }
    const auto file = dir / (stem + ".json");
    write_text_file(file, doc.dump(2) + "\n");
    return file;
}

}  // namespace cc
