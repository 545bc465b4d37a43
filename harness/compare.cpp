#include "harness/compare.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/atomic_file.h"
#include "engine/image_io.h"

namespace cc {
namespace {

OIIO::ImageBuf wrap(const Image& image) {
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    return OIIO::ImageBuf(spec, const_cast<float*>(image.pixels.data()));
}

}  // namespace

const char* verdict_name(Verdict v) {
    switch (v) {
        case Verdict::kPass:
            return "pass";
        case Verdict::kWarn:
            return "warn";
        case Verdict::kFail:
            return "fail";
    }
    return "?";
}

double max_value(const Image& image) {
    double m = 0;
    for (float v : image.pixels) m = std::max(m, static_cast<double>(v));
    return m;
}

CompareResult compare_images(const Image& a, const Image& b, const CompareThresholds& t) {
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("compare_images: images differ in size");
    }
    const OIIO::ImageBuf A = wrap(a), B = wrap(b);
    // One call per threshold pair: compare() counts over `fail` and over `warn` in one pass.
    const auto cr =
        OIIO::ImageBufAlgo::compare(A, B, static_cast<float>(t.fail), static_cast<float>(t.warn));
    CompareResult r;
    r.mean_error = cr.meanerror;
    r.rms_error = cr.rms_error;
    r.psnr = cr.PSNR;
    r.max_error = cr.maxerror;
    r.max_x = cr.maxx;
    r.max_y = cr.maxy;
    r.max_channel = cr.maxc;
    r.n_pixels = static_cast<long long>(a.width) * a.height;
    // Pixel counts are ours: OIIO 2.4.7.1 lets NaN pass (it skips the first non-finite value and
    // gives later ones a relative error of 0). Here a value fails unless |A − B| <= threshold,
    // so NaN always fails (unless both images hold NaN there); each pixel counts once.
    const double fail = t.fail, warn = t.warn;
    for (std::size_t p = 0; p < a.pixels.size(); p += 3) {
        bool over_fail = false, over_warn = false;
        for (std::size_t c = p; c < p + 3; ++c) {
            const double va = a.pixels[c], vb = b.pixels[c];
            if (std::isnan(va) && std::isnan(vb)) continue;
            const double d = std::abs(va - vb);
            over_fail |= !(d <= fail);
            over_warn |= !(d <= warn);
            if (std::isnan(d)) r.max_error = INFINITY;
        }
        r.n_fail += over_fail;
        r.n_warn += over_warn;
    }
    // Verdict order of idiff.cpp.
    const double n = static_cast<double>(r.n_pixels);
    if (r.n_fail <= t.allow_failures) {
        r.verdict = Verdict::kPass;
    } else if (static_cast<double>(r.n_fail) > t.fail_percent / 100 * n ||
               r.max_error > t.hard_fail) {
        r.verdict = Verdict::kFail;
    } else if (static_cast<double>(r.n_warn) > t.warn_percent / 100 * n ||
               r.max_error > t.hard_warn) {
        r.verdict = Verdict::kWarn;
    } else {
        r.verdict = Verdict::kPass;
    }
    return r;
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

void write_difference_map(const Image& a, const Image& b, double full_scale,
                          const std::filesystem::path& file) {
    Image out = difference_map(a, b, full_scale);
    // color_map output is display-referred: written as stored, not sRGB-encoded again.
    const auto tmp = temporary_sibling(file);
    OIIO::ImageBuf buf(OIIO::ImageSpec(a.width, a.height, 3, OIIO::TypeDesc::FLOAT),
                       out.pixels.data());
    if (!buf.write(tmp.string(),
                   file.extension() == ".exr" ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8)) {
        throw std::runtime_error(file.string() + ": cannot write: " + buf.geterror());
    }
    commit_file(tmp, file);
}

}  // namespace cc
