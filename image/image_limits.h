// What crosscheck accepts of an image file, checked on its header before any pixel is decoded:
// an 852 KB ZIP-compressed EXR can declare 12000x6000 pixels (864 MB as float RGB). Both readers
// use it: image/image_io (OpenEXR, libpng) and compare's OpenImageIO reader
// (harness/compare/image_algorithms.h). The limits are documented in docs/scene-format.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image.h"

namespace cc {

// Unless the caller knows the size: each side at most 16384 (the scene's /image limit) and at
// most 2^25 pixels (8192x4096, the largest environment map; 402 MB as float RGB).
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 25;

struct ImageLimits {
    int max_side = kMaxImageSide;
    std::int64_t max_pixels = kMaxImagePixels;
    int width = 0, height = 0;  // when both > 0, the only size accepted (ImageSizeMismatch)
    bool finite = false;        // every value finite, checked after decoding (NonFinitePixel)

    // Exactly width x height, every value finite: an image under test of a scene.
    static ImageLimits exactly(int width, int height);
};

// A rectangle of pixels as a header states it: origin and size (64-bit, as a header may
// overflow int).
struct ImageWindow {
    std::int64_t x = 0, y = 0, width = 0, height = 0;
    bool operator==(const ImageWindow&) const = default;
};

struct ImageHeader {
    ImageWindow data;     // the pixels stored
    ImageWindow display;  // the image's frame
    std::vector<std::string> channels;
};

// The header's size is not the one the caller asked for.
struct ImageSizeMismatch : std::runtime_error {
    ImageSizeMismatch(const std::string& what, std::int64_t w, std::int64_t h)
        : std::runtime_error(what), width(w), height(h) {}
    std::int64_t width, height;
};

// A decoded value is NaN or infinite.
struct NonFinitePixel : std::runtime_error {
    NonFinitePixel(const std::string& what, int px, int py, int c, float v)
        : std::runtime_error(what), x(px), y(py), channel(c), value(v) {}
    int x, y, channel;  // channel 0, 1, 2: R, G, B
    float value;
};

// Throws std::runtime_error naming `file` unless the data window is the display window from
// (0, 0), the channels are R, G, B and optionally A (in any order), and the size is within
// `limits`; ImageSizeMismatch when `limits` asks for another exact size.
void check_image_header(const std::filesystem::path& file, const ImageHeader& header,
                        const ImageLimits& limits);

// Throws NonFinitePixel naming `file`, the first non-finite value's pixel and channel.
void require_finite_pixels(const std::filesystem::path& file, const Image& image);

// "R, G, B" for a message.
std::string channel_list(const std::vector<std::string>& channels);

}  // namespace cc
