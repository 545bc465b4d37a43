// A deliberate engine bug, for tests and the report's self-check only: proves that comparisons
// and error attribution catch real faults. Never set in normal use. Applied by the direct-lighting
// module (engine/direct_lighting.h), so every integrator honours it.
#pragma once

#include <string>

namespace cc {

struct FaultInjection {
    enum class Kind {
        kNone,
        kUnclampedNdotL,  // lights behind the surface subtract ρd·|N·L| (a dropped ⟨N·L⟩ clamp)
        kScaleTerm,       // multiply `term` of the light named `light` (empty: every light)
    };
    Kind kind = Kind::kNone;
    unsigned term = 0;
    std::string light;  // by name, so the fault follows the light into scene variants
    double factor = 1;
};

}  // namespace cc
