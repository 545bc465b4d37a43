// Isolated outlier pixels apart from systematic differences (docs/report.md, "Isolated pixels").
// A pixel is over the threshold when some channel's |a − b| exceeds it (NaN included, as
// compare_images counts). An over pixel is *isolated* when none of its 8 neighbours is over;
// pixels outside the image are not over. Every other over pixel is part of a systematic
// difference: a shading error, an edge moved, a region off.
#pragma once

#include <utility>
#include <vector>

#include "image/image.h"

namespace cc {

struct Outliers {
    long long isolated = 0;
    std::vector<std::pair<int, int>> at;  // the first kOutliersListed isolated pixels, row by row
    double isolated_max_error = 0;        // the largest |a − b| among them
    long long systematic = 0;             // the other pixels over the threshold
    double elsewhere_max_error = 0;       // the largest |a − b| outside the isolated pixels
};

inline constexpr std::size_t kOutliersListed = 3;

// The two images must have the same size. The neighbour counts come from OpenImageIO
// (image_algorithms().neighbourhood_sum).
Outliers find_outliers(const Image& a, const Image& b, double threshold);

}  // namespace cc
