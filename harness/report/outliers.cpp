#include "harness/report/outliers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "harness/compare/image_algorithms.h"

namespace cc {

Outliers find_outliers(const Image& a, const Image& b, double threshold) {
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("find_outliers: images differ in size");
    }
    const std::size_t n = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    // Per pixel: 1 in every channel when over the threshold, and its largest difference.
    Image over(a.width, a.height);
    std::vector<double> largest(n, 0);
    for (std::size_t p = 0; p < n; ++p) {
        bool is_over = false;
        for (std::size_t c = 3 * p; c < 3 * p + 3; ++c) {
            const double va = a.pixels[c], vb = b.pixels[c];
            if (std::isnan(va) && std::isnan(vb)) continue;
            const double d = std::abs(va - vb);
            is_over |= !(d <= threshold);
            largest[p] = std::isnan(d) ? INFINITY : std::max(largest[p], d);
        }
        if (is_over) std::fill_n(over.pixels.begin() + static_cast<std::ptrdiff_t>(3 * p), 3, 1.f);
    }
    const Image around = image_algorithms().neighbourhood_sum(over);
    Outliers o;
    for (std::size_t p = 0; p < n; ++p) {
        const bool is_over = over.pixels[3 * p] > 0;
        // The 3×3 sum counts the pixel itself: 1 means no neighbour is over.
        if (is_over && around.pixels[3 * p] < 1.5f) {
            ++o.isolated;
            o.isolated_max_error = std::max(o.isolated_max_error, largest[p]);
            if (o.at.size() < kOutliersListed) {
                o.at.emplace_back(static_cast<int>(p % static_cast<std::size_t>(a.width)),
                                  static_cast<int>(p / static_cast<std::size_t>(a.width)));
            }
            continue;
        }
        o.systematic += is_over;
        o.elsewhere_max_error = std::max(o.elsewhere_max_error, largest[p]);
    }
    return o;
}

}  // namespace cc
