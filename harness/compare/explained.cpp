#include "harness/compare/explained.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cc {

Image excuse_explained(const Image& engine, const Image& reference, const ComputedBound& computed,
                       double fail, Explained& explained) {
    const Image& bound = computed.bound;
    if (engine.width != reference.width || engine.height != reference.height ||
        bound.width != engine.width || bound.height != engine.height) {
        throw std::invalid_argument("excuse_explained: the images differ in size");
    }
    explained = {};
    explained.by = computed.name;
    Image excused = reference;
    for (std::size_t i = 0; i < engine.pixels.size(); i += 3) {
        bool fails = false, within = true;
        double error = 0;
        for (std::size_t c = i; c < i + 3; ++c) {
            const double e = engine.pixels[c], r = reference.pixels[c], b = bound.pixels[c];
            error = std::max(error, std::abs(e - r));
            fails = fails || std::abs(e - r) > fail;
            within = within && r >= e - b - fail && r <= e + (computed.two_sided ? b : 0) + fail;
        }
        if (!fails || !within) continue;
        ++explained.pixels;
        explained.max_error = std::max(explained.max_error, error);
        std::copy_n(engine.pixels.begin() + static_cast<std::ptrdiff_t>(i), 3,
                    excused.pixels.begin() + static_cast<std::ptrdiff_t>(i));
    }
    return excused;
}

}  // namespace cc
