#include "harness/edges.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cc {
namespace {

// True if every channel of `value` lies in the range of `image` around (x, y), ± t.
bool within_neighbourhood(const Image& image, int x, int y, const Rgb& value, double t) {
    for (int c = 0; c < 3; ++c) {
        double lo = INFINITY, hi = -INFINITY;
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = std::clamp(x + dx, 0, image.width - 1);
                const int ny = std::clamp(y + dy, 0, image.height - 1);
                const double v = image.at(nx, ny)[c];
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
        if (!(value[c] >= lo - t && value[c] <= hi + t)) return false;
    }
    return true;
}

}  // namespace

EdgeSplit split_edges(const Image& a, const Image& b, double threshold) {
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("split_edges: images differ in size");
    }
    EdgeSplit s;
    s.mask = Image(a.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const Rgb va = a.at(x, y), vb = b.at(x, y);
            double diff = 0;
            for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(va[c] - vb[c]));
            if (!(diff > threshold)) {
                const double grey = 0.25 * std::clamp((vb.r + vb.g + vb.b) / 3, 0.0, 1.0);
                s.mask.set(x, y, {grey, grey, grey});
            } else if (within_neighbourhood(b, x, y, va, threshold) &&
                       within_neighbourhood(a, x, y, vb, threshold)) {
                ++s.edge_pixels;
                s.mask.set(x, y, {1, 0.85, 0});
            } else {
                ++s.shading_pixels;
                s.mask.set(x, y, {1, 0, 0});
            }
        }
    }
    return s;
}

}  // namespace cc
