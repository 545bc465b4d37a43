// Differences explained by a computed bound rather than allowed by a tolerance. A bound image B
// says, per pixel and channel, how much darker than the engine's image E the reference R may be
// for a reason the engine can compute (engine/integrator.h shadow_cache_bound). A pixel that fails
// the threshold f is explained when every channel satisfies
//   E − B − f ≤ R ≤ E + f,
// that is, the difference beyond the threshold is all in the bound's direction and within it.
#pragma once

#include "image/image.h"

namespace cc {

struct Explained {
    long long pixels = 0;  // failing pixels the bound explains
    double max_error = 0;  // the largest |E − R| among them
};

// The reference with every explained pixel replaced by the engine's, so that a comparison of E
// with it judges only the pixels the bound does not explain; `explained` counts them. The three
// images must have the same size.
Image excuse_explained(const Image& engine, const Image& reference, const Image& bound, double fail,
                       Explained& explained);

}  // namespace cc
