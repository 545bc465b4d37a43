#include "harness/compare/compare.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "harness/compare/image_algorithms.h"
#include "image/image_io.h"

namespace cc {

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
    const OiioCompareStats cr =
        image_algorithms().compare(a, b, static_cast<float>(t.fail), static_cast<float>(t.warn));
    CompareResult r;
    r.mean_error = cr.mean_error;
    r.rms_error = cr.rms_error;
    r.psnr = cr.psnr;
    r.max_error = cr.max_error;
    r.max_x = cr.max_x;
    r.max_y = cr.max_y;
    r.max_channel = cr.max_channel;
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
    return image_algorithms().difference_map(a, b, full_scale);
}

void write_difference_map(const Image& a, const Image& b, double full_scale,
                          const std::filesystem::path& file) {
    // color_map output is display-referred: written as stored, not sRGB-encoded again.
    write_image(difference_map(a, b, full_scale), file, {}, {.png = PngValues::kAsStored});
}

}  // namespace cc
