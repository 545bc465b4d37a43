// Differences explained by a computed bound rather than allowed by a tolerance. A bound image B
// says, per pixel and channel, how far from the engine's image E the reference R may lie for a
// reason the engine can compute: one-sided, how much darker (engine/integrator.h
// shadow_cache_bound: E − B ≤ R ≤ E), or two-sided, by how much either way
// (harness/compare/measured_twin.h, the tabulation bound: |R − E| ≤ B). A pixel that fails the
// threshold f is explained when every channel satisfies
//   E − B − f ≤ R ≤ E + f        (one-sided)
//   E − B − f ≤ R ≤ E + B + f    (two-sided),
// that is, the difference beyond the threshold is within the bound and, for a one-sided bound,
// in its direction.
#pragma once

#include <string>

#include "image/image.h"

namespace cc {

struct ComputedBound {
    Image bound;
    bool two_sided = false;
    std::string name;  // what it bounds, for the reader: "the shadow-cache bound"
};

struct Explained {
    long long pixels = 0;  // failing pixels the bound explains
    double max_error = 0;  // the largest |E − R| among them
    std::string by;        // the bound's name
};

// The reference with every explained pixel replaced by the engine's, so that a comparison of E
// with it judges only the pixels the bound does not explain; `explained` counts them. The three
// images must have the same size.
Image excuse_explained(const Image& engine, const Image& reference, const ComputedBound& bound,
                       double fail, Explained& explained);

}  // namespace cc
