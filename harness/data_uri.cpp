#include "harness/data_uri.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <openssl/evp.h>

#include <stdexcept>

#include "engine/sha256.h"
#include "harness/work_dir.h"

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

std::string encode(const Image& image, bool to_srgb, double exposure) {
    Image scaled = image;
    for (float& v : scaled.pixels) {
        v = static_cast<float>(std::clamp(v * exposure, 0.0, 1.0));
    }
    OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT),
                       scaled.pixels.data());
    OIIO::ImageBuf out = to_srgb ? OIIO::ImageBufAlgo::colorconvert(buf, "linear", "sRGB") : buf;
    const WorkDir dir("png");
    const auto file = dir.path() / "image.png";
    if (!out.write(file.string(), OIIO::TypeDesc::UINT8)) {
        throw std::runtime_error("cannot encode a PNG: " + out.geterror());
    }
    return "data:image/png;base64," + base64(read_file_bytes(file));
}

}  // namespace

std::string png_data_uri(const Image& image, double exposure) {
    return encode(image, true, exposure);
}

std::string display_png_data_uri(const Image& image) {
    return encode(image, false, 1.0);
}

}  // namespace cc
