// A linear RGB float image, row 0 at the top.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/vec3.h"

namespace cc {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;  // RGB interleaved, width·height·3

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 0.f) {}

    std::size_t index(int x, int y) const { return (static_cast<std::size_t>(y) * width + x) * 3; }
    Rgb at(int x, int y) const {
        const std::size_t i = index(x, y);
        return {pixels[i], pixels[i + 1], pixels[i + 2]};
    }
    void set(int x, int y, const Rgb& c) {
        const std::size_t i = index(x, y);
        pixels[i] = static_cast<float>(c.r);
        pixels[i + 1] = static_cast<float>(c.g);
        pixels[i + 2] = static_cast<float>(c.b);
    }
};

}  // namespace cc
