// Image files through OpenEXR and libpng, without OpenImageIO: `crosscheck render` and the tests
// that make no comparison do not load its tree of shared libraries. Pixel values are encoded
// and decoded with OpenImageIO's own inline conversions (fmath.h, color.h), so a file holds the
// bits OpenImageIO would write. Writes are atomic: a temporary file in the target folder, renamed
// over the target once complete, so a reader never sees half an image.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "image/image.h"
#include "image/image_limits.h"

namespace cc {

using ImageMetadata = std::map<std::string, std::string>;

// How a PNG's 8 bits encode the image: the linear image sRGB-encoded, or values as stored (an
// image that is already display-referred, such as a colour map). EXR always stores linear float.
enum class PngValues { kSrgb, kAsStored };

// ZIP (blocks of 16 rows, deflated) or none. At 1024² an uncompressed EXR is 12.6 MB and written
// in a tenth of ZIP's time, which is longer than the render (docs/performance.md, section 2).
enum class ExrCompression { kZip, kNone };

struct ImageWriteOptions {
    PngValues png = PngValues::kSrgb;
    ExrCompression exr = ExrCompression::kZip;
};

// True for the extensions write_image writes: `.exr` and `.png`, in any case.
bool writable_image_extension(const std::filesystem::path& file);

// `.exr`: linear 32-bit float R, G, B. `.png`: 8-bit RGB. Metadata become string attributes
// (EXR) or tEXt chunks (PNG). Throws std::runtime_error naming the file on failure, and
// std::invalid_argument for another extension; the target is then untouched.
void write_image(const Image& image, const std::filesystem::path& file,
                 const ImageMetadata& metadata = {}, const ImageWriteOptions& options = {});

// The image as the bytes of an 8-bit RGB PNG file.
std::string png_bytes(const Image& image, PngValues values, const ImageMetadata& metadata = {});

// Reads an EXR's R, G, B channels as float (half and float as stored), or an 8- or 16-bit RGB
// PNG normalised to [0, 1] (no transfer function is undone). The header (OpenEXR's, the PNG's
// IHDR) is checked against `limits` (image/image_limits.h) before any pixel is allocated: a
// data window that is not the display window from (0, 0), channels other than R, G, B (and A),
// a size over the limits. Throws std::runtime_error naming the file on failure,
// ImageSizeMismatch for another size than `limits` asks for, NonFinitePixel when `limits` asks
// for finite values (other formats: harness/image_algorithms).
Image read_image(const std::filesystem::path& file, const ImageLimits& limits = {});

// An EXR header's string attributes (the metadata write_image stored). Throws
// std::runtime_error naming the file when it is not a readable EXR.
ImageMetadata read_exr_metadata(const std::filesystem::path& file);

}  // namespace cc
