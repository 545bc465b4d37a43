// The tolerance a renderer under test is held to (docs/testing-your-renderer.md, "The
// tolerances"): the scene's own, or a looser one stated with its reason (`check` and `report
// --tolerance-scale F --tolerance-reason TEXT`): the scene's fail_steps and hard_fail times F
// (F ≥ 1), its fail_percent as it is. The statistical z-test of a sampled reference has no
// tolerance and is not loosened.
#pragma once

#include <string>

#include "scene/scene.h"

namespace cc {

struct HeldTolerance {
    double scale = 1;
    std::string reason;  // why the renderer is held to the looser one: required with scale ≠ 1

    bool loosened() const { return scale != 1; }
    // "held to the scene's tolerance" or "held to 4 x the scene's tolerance (fail_steps 8,
    // hard_fail 0.004): REASON", then the scene's reason.
    std::string describe(const Tolerance& scene) const;
};

// The scene with its meta.tolerance held so (a copy; the scene must state a tolerance).
Scene held_to(const Scene& scene, const HeldTolerance& held);

// Throws std::invalid_argument for a scale under 1 (or not finite) or a loosened tolerance
// without a reason.
void validate_held_tolerance(const HeldTolerance& held);

}  // namespace cc
