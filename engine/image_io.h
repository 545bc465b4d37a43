// Image files through OpenImageIO. Writes are atomic: a temporary file in the target folder,
// renamed over the target once complete, so a reader never sees half an image.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "engine/image.h"

namespace cc {

using ImageMetadata = std::map<std::string, std::string>;

// `.exr`: linear 32-bit float RGB (ZIP). `.png`: sRGB-encoded 8-bit. Other extensions are
// written as OpenImageIO does for them, linear. Metadata become string attributes.
// Throws std::runtime_error naming the file on failure; the target is then untouched.
void write_image(const Image& image, const std::filesystem::path& file,
                 const ImageMetadata& metadata = {});

// Reads the first three channels as float, values as stored (integer formats normalised to
// [0, 1]; no transfer function is undone). Throws std::runtime_error naming the file on failure.
Image read_image(const std::filesystem::path& file);

}  // namespace cc
