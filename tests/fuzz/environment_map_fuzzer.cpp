// libFuzzer target for environment maps as the scene loader reads them: each input is written as
// the map file of a fixed version 3 scene, which is then loaded (read_image's EXR decoding, then
// the loader's checks: 2:1, every texel finite and >= 0). The scene must load or be rejected
// with a SceneError, never crash, hang or trip a sanitizer. The map lives in a folder of this
// process's own, under TMPDIR (or /tmp), removed at exit.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene/scene_loader.h"

namespace {

const char* const kScene = R"({
  "crosscheck_scene": 3,
  "image": {"width": 8, "height": 6},
  "camera": {"type": "perspective", "position": [0, 1, 5], "look_at": [0, 0, 0],
             "up": [0, 1, 0], "fov_degrees": 45},
  "environment": {"file": "map.exr", "strength": 1, "rotation_degrees": 0,
                  "interpolation": "closest", "visible_to_camera": true,
                  "sampling": "importance", "samples": 4, "seed": 1},
  "lights": [],
  "materials": {"white": {"diffuse": [0.8, 0.8, 0.8]}},
  "objects": [{"name": "ball", "type": "sphere", "center": [0, 0, 0], "radius": 1,
               "material": "white"}]
})";

struct Folder {
    std::filesystem::path path;
    Folder() {
        const char* tmp = std::getenv("TMPDIR");
        path = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
               ("crosscheck_environment_map_fuzzer_" + std::to_string(::getpid()));
        std::filesystem::create_directories(path);
    }
    ~Folder() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Folder folder;
    {
        std::ofstream out(folder.path / "map.exr", std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        if (!out) std::abort();
    }
    try {
        (void)cc::parse_scene(kScene, folder.path / "scene.json");
    } catch (const cc::SceneError&) {
    }
    return 0;
}
