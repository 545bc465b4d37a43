#include "harness/compare/edges.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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

double local_range(const Image& image, int x, int y, int c) {
    double lo = INFINITY, hi = -INFINITY;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const double v = image.at(std::clamp(x + dx, 0, image.width - 1),
                                      std::clamp(y + dy, 0, image.height - 1))[c];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    return hi - lo;
}

// Central-difference gradient of channel c (pixels per unit offset).
std::pair<double, double> gradient(const Image& image, int x, int y, int c) {
    const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, image.width - 1);
    const int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, image.height - 1);
    const double gx = x1 > x0 ? (image.at(x1, y)[c] - image.at(x0, y)[c]) / (x1 - x0) : 0;
    const double gy = y1 > y0 ? (image.at(x, y1)[c] - image.at(x, y0)[c]) / (y1 - y0) : 0;
    return {gx, gy};
}

double max_abs_diff(const Rgb& a, const Rgb& b) {
    double d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[c] - b[c]));
    return d;
}

}  // namespace

EdgeSplit split_edges(const Image& a, const Image& b, double threshold) {
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("split_edges: images differ in size");
    }
    // The global sub-pixel shift d, robustly: the median, over smooth differing pixels whose
    // gradient points mostly along x (or y), of the shift each implies, r / g. Pixels beside a
    // silhouette have gradients that span the edge; the median ignores them.
    std::vector<double> along_x, along_y;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const double diff = max_abs_diff(a.at(x, y), b.at(x, y));
            if (!(diff > threshold)) continue;
            for (int c = 0; c < 3; ++c) {
                if (diff >= 0.5 * local_range(b, x, y, c)) continue;  // flipped: no gradient
                const auto [gx, gy] = gradient(b, x, y, c);
                const double r = a.at(x, y)[c] - b.at(x, y)[c];
                if (std::abs(gx) > 2 * std::abs(gy) && std::abs(gx) > threshold) {
                    along_x.push_back(r / gx);
                } else if (std::abs(gy) > 2 * std::abs(gx) && std::abs(gy) > threshold) {
                    along_y.push_back(r / gy);
                }
            }
        }
    }
    auto median = [](std::vector<double>& v) {
        if (v.empty()) return 0.0;
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        return std::clamp(v[v.size() / 2], -1.0, 1.0);
    };
    const double dx = median(along_x), dy = median(along_y);
    auto explained = [&](int x, int y) {
        const Rgb va = a.at(x, y), vb = b.at(x, y);
        bool shift = true, flip = true;
        for (int c = 0; c < 3; ++c) {
            const double diff = std::abs(va[c] - vb[c]);
            if (!(diff > threshold)) continue;
            const auto [gx, gy] = gradient(b, x, y, c);
            const double predicted = vb[c] + dx * gx + dy * gy;
            shift = shift && std::abs(va[c] - predicted) <= 2 * threshold + 0.5 * diff;
            flip = flip && diff >= 0.5 * local_range(b, x, y, c);
        }
        return shift || flip;
    };

    EdgeSplit s;
    s.mask = Image(a.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const Rgb va = a.at(x, y), vb = b.at(x, y);
            if (!(max_abs_diff(va, vb) > threshold)) {
                const double grey = 0.25 * std::clamp((vb.r + vb.g + vb.b) / 3, 0.0, 1.0);
                s.mask.set(x, y, {grey, grey, grey});
            } else if (within_neighbourhood(b, x, y, va, threshold) &&
                       within_neighbourhood(a, x, y, vb, threshold) && explained(x, y)) {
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
