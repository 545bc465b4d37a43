#include "image/image_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cc {
namespace {

std::string size_text(std::int64_t width, std::int64_t height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

std::string window_text(const ImageWindow& w) {
    return size_text(w.width, w.height) + " from (" + std::to_string(w.x) + ", " +
           std::to_string(w.y) + ")";
}

}  // namespace

ImageLimits ImageLimits::exactly(int width, int height) {
    ImageLimits limits;
    limits.max_side = std::max({limits.max_side, width, height});
    limits.max_pixels = std::int64_t{width} * height;
    limits.width = width;
    limits.height = height;
    limits.finite = true;
    return limits;
}

std::string channel_list(const std::vector<std::string>& channels) {
    std::string text;
    for (const auto& c : channels) text += (text.empty() ? "" : ", ") + c;
    return text.empty() ? "none" : text;
}

void check_image_header(const std::filesystem::path& file, const ImageHeader& header,
                        const ImageLimits& limits) {
    const std::string name = file.string();
    if (header.data != header.display || header.data.x != 0 || header.data.y != 0) {
        // A data window elsewhere would be read as black or shifted pixels.
        throw std::runtime_error(name + ": the data window is " + window_text(header.data) +
                                 ", the display window " + window_text(header.display) +
                                 "; expected both the same, from (0, 0)");
    }
    std::vector<std::string> sorted = header.channels;
    std::sort(sorted.begin(), sorted.end());
    const std::vector<std::string> rgb{"B", "G", "R"}, rgba{"A", "B", "G", "R"};
    if (sorted != rgb && sorted != rgba) {
        // Other channels (X, Y, Z; a layer's diffuse.R) are not this image's linear RGB.
        throw std::runtime_error(name + ": channels " + channel_list(header.channels) +
                                 "; expected R, G, B and optionally A");
    }
    const std::int64_t w = header.data.width, h = header.data.height;
    if (limits.width > 0 && limits.height > 0 && (w != limits.width || h != limits.height)) {
        throw ImageSizeMismatch(name + ": the image is " + size_text(w, h) + ", expected " +
                                    size_text(limits.width, limits.height) + " (not decoded)",
                                w, h);
    }
    if (w < 1 || h < 1 || w > limits.max_side || h > limits.max_side || w * h > limits.max_pixels) {
        throw std::runtime_error(name + ": the image is " + size_text(w, h) +
                                 ", over the limit of " + std::to_string(limits.max_side) +
                                 " per side and " + std::to_string(limits.max_pixels) +
                                 " pixels (not decoded)");
    }
}

void require_finite_pixels(const std::filesystem::path& file, const Image& image) {
    const auto it = std::find_if(image.pixels.begin(), image.pixels.end(),
                                 [](float v) { return !std::isfinite(v); });
    if (it == image.pixels.end()) return;
    const std::size_t i = static_cast<std::size_t>(it - image.pixels.begin());
    const int x = static_cast<int>(i / 3 % static_cast<std::size_t>(image.width));
    const int y = static_cast<int>(i / 3 / static_cast<std::size_t>(image.width));
    const int c = static_cast<int>(i % 3);
    char value[32];
    std::snprintf(value, sizeof value, "%g", static_cast<double>(*it));
    throw NonFinitePixel(file.string() + ": pixel (" + std::to_string(x) + ", " +
                             std::to_string(y) + ") channel " + "RGB"[c] + " is " + value +
                             ", expected a finite value",
                         x, y, c, *it);
}

}  // namespace cc
