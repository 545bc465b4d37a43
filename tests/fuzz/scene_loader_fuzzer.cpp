// libFuzzer target for the scene loader: any byte string must either load or be rejected with a
// SceneError, never crash, hang or trip a sanitizer. Mesh paths stay inside a folder that does
// not exist, so the fuzzer reads no files.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    cc::LoadOptions options;
    options.max_triangles = 1 << 16;
    try {
        (void)cc::parse_scene(std::string_view(reinterpret_cast<const char*>(data), size),
                              "/nonexistent-fuzz-dir/scene.json", options);
    } catch (const cc::SceneError&) {
    }
    return 0;
}
