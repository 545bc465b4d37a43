// OpenImageIO's image algorithms (compare, colour maps, reading any format it knows), built into
// a shared library of their own, lib/libcrosscheck_oiio.so, and loaded with dlopen the first time
// a command needs one. Linking OpenImageIO loads about 260 shared libraries (OpenCV, GDAL,
// FFmpeg, OpenVDB, ...) at every start, about 0.3 s (docs/performance.md), so nothing links this
// library: `render`, `export`, the help and every test that compares no image start without them.
#pragma once

#include <filesystem>

#include "image/image.h"

namespace cc {

// What OpenImageIO's ImageBufAlgo::compare reports for two images of the same size.
struct OiioCompareStats {
    double mean_error = 0, rms_error = 0, psnr = 0, max_error = 0;
    int max_x = 0, max_y = 0, max_channel = 0;
};

struct ImageAlgorithms {
    // ImageBufAlgo::compare with the fail and warn thresholds.
    OiioCompareStats (*compare)(const Image& a, const Image& b, float fail, float warn);
    // Per-pixel mean over channels of |A − B| / full_scale through color_map("inferno").
    Image (*difference_map)(const Image& a, const Image& b, double full_scale);
    // R, G, B of any image OpenImageIO reads, as float, its header checked first against
    // image/image_limits.h's default limits (the size, the windows, the channels); throws
    // std::runtime_error naming the file, NotRegularFile for a FIFO, a device, a directory.
    Image (*read_any_image)(const std::filesystem::path& file);
    // Per channel, the sum of each pixel's 3×3 neighbourhood, the pixel included, pixels outside
    // the image counting 0 (ImageBufAlgo::convolve with a 3×3 box of ones).
    Image (*neighbourhood_sum)(const Image& image);
};

// The library's functions, loaded on first use from lib/ beside the executable's bin/. Throws
// std::runtime_error naming the library if it cannot be loaded.
const ImageAlgorithms& image_algorithms();

}  // namespace cc

// The library's one exported symbol.
extern "C" const cc::ImageAlgorithms* crosscheck_image_algorithms();
