// The 16 lanes of a packet as a structure of arrays: lane k of every quantity side by side, so
// the same arithmetic on all lanes compiles to vector instructions (a 4×4 packet of primary rays
// and everything computed from its hits: engine/integrator.cpp).
//
// Functions that loop over lanes are compiled twice, CROSSCHECK_LANE_CLONES, for x86-64-v3
// (AVX2: 4 doubles per instruction) and for the baseline (SSE2: 2), and the loader picks the
// clone the processor runs (GCC's target_clones, an ifunc). Both clones round every operation
// the same way, so an image does not depend on the processor: IEEE division and square root are
// correctly rounded at any width, and the build contracts no a·b + c into a fused multiply-add
// (-ffp-contract=off, CMakeLists.txt), which x86-64-v3 would otherwise allow. The sanitizer
// preset builds without the clones (CROSSCHECK_LANE_CLONES=OFF), so `make test-sanitizers`
// checks the baseline code against the one-point-at-a-time functions, as `make test` checks the
// clone the machine picks.
#pragma once

#include <array>

#include "core/vec3.h"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(CROSSCHECK_NO_LANE_CLONES)
#define CROSSCHECK_LANE_CLONES [[gnu::target_clones("arch=x86-64-v3", "default")]]
#else
#define CROSSCHECK_LANE_CLONES
#endif

namespace cc {

inline constexpr int kLanes = 16;

// A vector per lane.
struct Vec3Lanes {
    alignas(64) std::array<double, kLanes> x{}, y{}, z{};

    Vec3 at(int k) const { return {x[k], y[k], z[k]}; }
    void set(int k, const Vec3& v) {
        x[k] = v.x;
        y[k] = v.y;
        z[k] = v.z;
    }
};

// Points, some lanes without one (a primary ray that hit nothing). A lane without a point keeps
// a finite placeholder, so the arithmetic of all 16 lanes stays on ordinary numbers.
struct PointLanes {
    Vec3Lanes p;
    std::array<bool, kLanes> present{};
};

}  // namespace cc
