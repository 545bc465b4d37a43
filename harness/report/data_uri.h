#pragma once

#include <string>

#include "image/image.h"

namespace cc {

// The image as an sRGB 8-bit PNG in a data: URI, so a report is one file that opens offline.
// Values are clamped to [0, 1] after multiplying by `exposure`.
std::string png_data_uri(const Image& image, double exposure = 1.0);

// Same, for an image that is already display-referred (a colour map): no sRGB encoding.
std::string display_png_data_uri(const Image& image);

std::string base64(const std::string& bytes);

}  // namespace cc
