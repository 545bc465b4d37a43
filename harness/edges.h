// Tells sub-pixel edge shifts apart from shading errors (the idea of rendiff's two-way
// neighbourhood comparison and pixelmatch's anti-aliasing detector, harness-anchors.md §6).
// A pixel that differs by more than `threshold` is an *edge* pixel when each image's value lies
// within the per-channel range of the other image's 3×3 neighbourhood (widened by `threshold`):
// what a silhouette or shadow edge, or a smooth gradient, moved by less than a pixel produces.
// Any other differing pixel is a *shading* error.
#pragma once

#include "engine/image.h"

namespace cc {

struct EdgeSplit {
    long long edge_pixels = 0;
    long long shading_pixels = 0;
    // Red: shading error; yellow: edge shift; the rest: the second image dimmed to grey.
    Image mask;
};

EdgeSplit split_edges(const Image& a, const Image& b, double threshold);

}  // namespace cc
