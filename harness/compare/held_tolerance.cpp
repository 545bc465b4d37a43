#include "harness/compare/held_tolerance.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace cc {

std::string HeldTolerance::describe(const Tolerance& scene) const {
    if (!loosened()) return "held to the scene's tolerance: " + scene.reason;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "held to %g x the scene's tolerance (fail_steps %g, hard_fail %g, fail_percent "
                  "%g): ",
                  scale, scene.fail_steps * scale, scene.hard_fail * scale, scene.fail_percent);
    return buf + reason + "; the scene's: " + scene.reason;
}

Scene held_to(const Scene& scene, const HeldTolerance& held) {
    Scene s = scene;
    if (!s.meta.tolerance) {
        throw std::runtime_error(scene.source.string() + ": the scene states no meta.tolerance");
    }
    Tolerance& t = *s.meta.tolerance;
    t.reason = held.describe(t);
    t.fail_steps *= held.scale;
    t.hard_fail *= held.scale;
    return s;
}

namespace {
std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
}  // namespace

void validate_held_tolerance(const HeldTolerance& held) {
    if (!std::isfinite(held.scale) || held.scale < 1) {
        throw std::invalid_argument("--tolerance-scale " + number(held.scale) +
                                    ": expected a number >= 1 (a looser tolerance, never a "
                                    "tighter one)");
    }
    if (held.loosened() && held.reason.empty()) {
        throw std::invalid_argument("--tolerance-scale " + number(held.scale) +
                                    ": needs --tolerance-reason, why the renderer under test is "
                                    "held to a looser tolerance than the scene's");
    }
}

}  // namespace cc
