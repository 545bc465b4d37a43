// A deliberate engine bug, for tests and the report's self-check only: proves that comparisons
// and error attribution catch real faults. Never set in normal use. Applied by the direct-lighting
// module (engine/direct_lighting.h), so every integrator honours it.
#pragma once

#include <string>

namespace cc {

struct FaultInjection {
    enum class Kind {
        kNone,
        // The scene's lights behind the surface subtract ρd·|N·L| (a dropped ⟨N·L⟩ clamp).
        kUnclampedNdotL,
        // Multiply `term` of the light named `light` (empty: every light and the environment).
        kScaleTerm,
    };
    // The environment is the light named Environment::kLightName (scene.h): its directions' terms
    // are scaled wherever the direct-lighting module shades them (every direction of the local
    // estimate, the importance sample of the path tracer's next-event estimate); what a path's
    // BSDF direction finds of the map is a radiance, no light's term, and is left as it is.
    Kind kind = Kind::kNone;
    unsigned term = 0;
    std::string light;  // by name, so the fault follows the light into scene variants
    double factor = 1;
};

}  // namespace cc
