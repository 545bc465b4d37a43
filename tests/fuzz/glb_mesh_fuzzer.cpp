// libFuzzer target for binary glTF mesh files (scene/glb_mesh.h): any byte string must either
// read as a mesh or be refused with a GlbMeshError, never crash, hang or trip a sanitizer. A
// mesh that reads has every triangle's indices below its vertex count.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "scene/glb_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const cc::TriangleMesh mesh = cc::parse_glb_mesh(
            std::string_view(reinterpret_cast<const char*>(data), size), std::size_t{1} << 16);
        for (const auto& t : mesh.triangles) {
            for (std::uint32_t i : t) {
                if (i >= mesh.positions.size()) std::abort();
            }
        }
        if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) std::abort();
    } catch (const cc::GlbMeshError&) {
    }
    return 0;
}
