// Rays traced by one thread of a render, by kind (summed into RenderStats).
#pragma once

#include <cstdint>

namespace cc {

struct RayCounts {
    std::uint64_t primary = 0, shadow = 0, reflection = 0, transmitted = 0;

    RayCounts& operator+=(const RayCounts& o) {
        primary += o.primary;
        shadow += o.shadow;
        reflection += o.reflection;
        transmitted += o.transmitted;
        return *this;
    }
};

}  // namespace cc
