#include "engine/image_io.h"

#include "engine/atomic_file.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <stdexcept>
#include <system_error>

namespace cc {

void write_image(const Image& image, const std::filesystem::path& file,
                 const ImageMetadata& metadata) {
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf linear(spec, const_cast<float*>(image.pixels.data()));
    std::string ext = file.extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));

    OIIO::ImageBuf out;
    if (ext == ".png") {
        out = OIIO::ImageBufAlgo::colorconvert(linear, "linear", "sRGB");
    } else {
        out.copy(linear);
        if (ext == ".exr") out.specmod().attribute("compression", "zip");
    }
    if (out.has_error()) throw std::runtime_error(file.string() + ": " + out.geterror());
    for (const auto& [key, value] : metadata) out.specmod().attribute(key, value);

    const auto tmp = temporary_sibling(file);
    if (!out.write(tmp.string(), ext == ".png" ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT)) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(file.string() + ": cannot write: " + out.geterror());
    }
    commit_file(tmp, file);
}

Image read_image(const std::filesystem::path& file) {
    OIIO::ImageBuf buf(file.string());
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        throw std::runtime_error(file.string() + ": cannot read image: " + buf.geterror());
    }
    const OIIO::ImageSpec& spec = buf.spec();
    if (spec.nchannels < 3) {
        throw std::runtime_error(file.string() + ": expected an RGB image, got " +
                                 std::to_string(spec.nchannels) + " channel(s)");
    }
    Image image(spec.width, spec.height);
    OIIO::ROI roi(0, spec.width, 0, spec.height, 0, 1, 0, 3);
    if (!buf.get_pixels(roi, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        throw std::runtime_error(file.string() + ": cannot decode pixels: " + buf.geterror());
    }
    return image;
}

}  // namespace cc
