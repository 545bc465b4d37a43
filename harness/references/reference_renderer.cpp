#include "harness/references/reference_renderer.h"

#include <stdexcept>

#include "exporters/blender/blender_exporter.h"
#include "exporters/povray/povray_exporter.h"
#include "harness/references/blender_renderer.h"
#include "harness/references/povray_renderer.h"

namespace cc {

const std::vector<ReferenceRendererKind>& reference_renderer_kinds() {
    static const std::vector<ReferenceRendererKind> kinds = {
        {"povray", [](const Scene& s) { export_povray(s); }, make_povray_reference_renderer},
        {"blender", [](const Scene& s) { export_blender(s); }, make_blender_reference_renderer},
    };
    return kinds;
}

const ReferenceRendererKind& reference_renderer_kind(std::string_view name) {
    for (const auto& kind : reference_renderer_kinds()) {
        if (kind.name == name) return kind;
    }
    throw std::invalid_argument("unknown reference renderer \"" + std::string(name) + "\"");
}

}  // namespace cc
