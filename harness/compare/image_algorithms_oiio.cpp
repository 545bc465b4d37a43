// The body of libcrosscheck_oiio.so (harness/compare/image_algorithms.h): everything crosscheck
// asks of OpenImageIO's library. Built with hidden visibility, so its calls bind inside it.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <stdexcept>
#include <string>

#include "core/regular_file.h"
#include "harness/compare/image_algorithms.h"
#include "image/image_limits.h"

namespace cc {
namespace {

OIIO::ImageBuf wrap(const Image& image) {
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    return OIIO::ImageBuf(spec, const_cast<float*>(image.pixels.data()));
}

OiioCompareStats compare(const Image& a, const Image& b, float fail, float warn) {
    const OIIO::ImageBuf A = wrap(a), B = wrap(b);
    // One call per threshold pair: compare() counts over `fail` and over `warn` in one pass.
    const auto cr = OIIO::ImageBufAlgo::compare(A, B, fail, warn);
    return {cr.meanerror, cr.rms_error, cr.PSNR, cr.maxerror, cr.maxx, cr.maxy, cr.maxc};
}

Image difference_map(const Image& a, const Image& b, double full_scale) {
    const OIIO::ImageBuf A = wrap(a), B = wrap(b);
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(A, B);
    // Explicit weights: OIIO 2.4.7.1 pads the default weight only to the output's channel count
    // and reads past it for the others.
    const float ones[3] = {1.f, 1.f, 1.f};
    OIIO::ImageBuf sum = OIIO::ImageBufAlgo::channel_sum(diff, ones);
    const float scale = full_scale > 0 ? static_cast<float>(1.0 / (3 * full_scale)) : 1.f;
    OIIO::ImageBuf scaled = OIIO::ImageBufAlgo::mul(sum, scale);
    OIIO::ImageBuf map = OIIO::ImageBufAlgo::color_map(scaled, 0, "inferno");
    if (map.has_error()) throw std::runtime_error("difference map: " + map.geterror());
    Image out(a.width, a.height);
    map.get_pixels(OIIO::ROI(0, a.width, 0, a.height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT,
                   out.pixels.data());
    return out;
}

// The header (ImageInput's spec) is checked before any pixel is allocated, against the limits
// of image/image_limits.h, as cc::read_image checks its own.
Image read_any_image(const std::filesystem::path& file) {
    require_regular_file(file);  // opening a FIFO would wait for a writer
    const auto in = OIIO::ImageInput::open(file.string());
    if (!in) throw std::runtime_error(file.string() + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec spec = in->spec();
    check_image_header(file,
                       {{spec.x, spec.y, spec.width, spec.height},
                        {spec.full_x, spec.full_y, spec.full_width, spec.full_height},
                        spec.channelnames},
                       ImageLimits{});
    // OpenImageIO orders R, G, B (then A) first; the first three are read.
    if (spec.channelnames[0] != "R" || spec.channelnames[1] != "G" || spec.channelnames[2] != "B" ||
        spec.depth != 1) {
        throw std::runtime_error(file.string() + ": channels " + channel_list(spec.channelnames) +
                                 " (depth " + std::to_string(spec.depth) +
                                 "); expected R, G, B first, in one plane");
    }
    Image image = Image::uninitialized(spec.width, spec.height);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        throw std::runtime_error(file.string() + ": cannot read image: " + in->geterror());
    }
    return image;
}

Image neighbourhood_sum(const Image& image) {
    // A one-pixel black border around the image, so that every neighbour convolve reads lies in
    // the data window and none is made up by its wrap mode.
    OIIO::ImageBuf padded(
        OIIO::ImageSpec(image.width + 2, image.height + 2, 3, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::zero(padded);
    const OIIO::ImageBuf src = wrap(image);
    OIIO::ImageBufAlgo::paste(padded, 1, 1, 0, 0, src);
    OIIO::ImageSpec kernel_spec(3, 3, 1, OIIO::TypeDesc::FLOAT);
    kernel_spec.x = kernel_spec.y = -1;  // centred on the pixel
    OIIO::ImageBuf kernel(kernel_spec);
    const float one = 1.f;
    OIIO::ImageBufAlgo::fill(kernel, {&one, 1});
    const OIIO::ROI inside(1, image.width + 1, 1, image.height + 1, 0, 1, 0, 3);
    OIIO::ImageBuf sum = OIIO::ImageBufAlgo::convolve(padded, kernel, false, inside);
    if (sum.has_error()) throw std::runtime_error("neighbourhood sum: " + sum.geterror());
    Image out(image.width, image.height);
    sum.get_pixels(inside, OIIO::TypeDesc::FLOAT, out.pixels.data());
    return out;
}

constexpr ImageAlgorithms kAlgorithms{compare, difference_map, read_any_image, neighbourhood_sum};

}  // namespace
}  // namespace cc

extern "C" __attribute__((visibility("default"))) const cc::ImageAlgorithms*
crosscheck_image_algorithms() {
    return &cc::kAlgorithms;
}
