// libFuzzer target for OBJ mesh files (scene/obj_mesh.h): any byte string must either read as a
// mesh or be refused with an ObjMeshError, never crash, hang or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scene/obj_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        (void)cc::parse_obj_mesh(std::string_view(reinterpret_cast<const char*>(data), size),
                                 std::size_t{1} << 16);
    } catch (const cc::ObjMeshError&) {
    }
    return 0;
}
