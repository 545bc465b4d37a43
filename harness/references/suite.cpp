#include "harness/references/suite.h"

#include <algorithm>
#include <stdexcept>

#include "exporters/unsupported_feature.h"
#include "harness/references/reference_renderer.h"
#include "scene/scene_loader.h"

namespace cc {

std::vector<std::filesystem::path> list_scenes(const std::filesystem::path& dir) {
    if (!std::filesystem::is_directory(dir)) {
        throw std::runtime_error(dir.string() + ": no such scene folder");
    }
    std::vector<std::filesystem::path> scenes;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.is_regular_file() && entry.path().extension() == ".json") {
            scenes.push_back(entry.path());
        }
    }
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

Scene load_suite_scene(const std::filesystem::path& file) {
    Scene scene = load_scene(file);
    for (std::size_t i = 0; i < scene.meta.references.size(); ++i) {
        const std::string& name = scene.meta.references[i];
        try {
            reference_renderer_kind(name).require_exact(scene);
        } catch (const UnsupportedFeature& e) {
            throw SceneError(file.string(), "/meta/references/" + std::to_string(i),
                             "\"" + name + "\" cannot reproduce this scene exactly: " + e.what());
        }
    }
    return scene;
}

}  // namespace cc
