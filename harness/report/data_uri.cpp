#include "harness/report/data_uri.h"

#include <openssl/evp.h>

#include <algorithm>

#include "harness/common/stage_clock.h"
#include "image/image_io.h"

namespace cc {

std::string base64(const std::string& bytes) {
    std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');
    const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                  reinterpret_cast<const unsigned char*>(bytes.data()),
                                  static_cast<int>(bytes.size()));
    out.resize(static_cast<std::size_t>(n));
    return out;
}

namespace {

std::string encode(const Image& image, PngValues values, double exposure) {
    const StageClock clock("PNG encoding");
    Image scaled = image;
    for (float& v : scaled.pixels) {
        v = static_cast<float>(std::clamp(v * exposure, 0.0, 1.0));
    }
    return "data:image/png;base64," + base64(png_bytes(scaled, values));
}

}  // namespace

std::string png_data_uri(const Image& image, double exposure) {
    return encode(image, PngValues::kSrgb, exposure);
}

std::string display_png_data_uri(const Image& image) {
    return encode(image, PngValues::kAsStored, 1.0);
}

}  // namespace cc
