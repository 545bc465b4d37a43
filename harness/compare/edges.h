// Tells sub-pixel edge shifts apart from shading errors (the idea of rendiff's two-way
// neighbourhood comparison and pixelmatch's anti-aliasing detector).
// A pixel that differs by more than `threshold` is an *edge* pixel when
//  1. each image's value lies within the per-channel range of the other image's 3×3
//     neighbourhood (widened by `threshold`): nothing new appeared, values only moved; and
//  2. either the pixel took a value from across a discontinuity (its difference is at least
//     half of b's local range: a silhouette or shadow edge moved past its centre), or the whole
//     image's sub-pixel shift explains it: a − b ≈ d·∇b, with one d ∈ [−1, 1]² fitted by least
//     squares over the differing pixels (a camera moved by a fraction of a pixel).
// Any other differing pixel is a *shading* error: a 5 % brighter highlight stays within its
// neighbourhood's range, but neither flips across an edge nor follows one global shift.
#pragma once

#include "image/image.h"

namespace cc {

struct EdgeSplit {
    long long edge_pixels = 0;
    long long shading_pixels = 0;
    // Red: shading error; yellow: edge shift; the rest: the second image dimmed to grey.
    Image mask;
};

EdgeSplit split_edges(const Image& a, const Image& b, double threshold);

}  // namespace cc
