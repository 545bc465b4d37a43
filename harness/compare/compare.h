// Per-pixel image comparison with idiff's semantics (OpenImageIO's src/idiff/idiff.cpp), on
// OpenImageIO's ImageBufAlgo::compare.
//   A value fails when |A − B| > fail; each pixel counts once in n_fail/n_warn across channels.
//   Verdict (OpenImageIO 2.4's idiff.cpp, in this order): n_fail ≤ allow_failures → pass;
//   n_fail > fail_percent% of pixels or max error > hard_fail → fail; n_warn > warn_percent% of
//   pixels or max error > hard_warn → warn; else pass.
#pragma once

#include <filesystem>
#include <limits>
#include <string>

#include "image/image.h"

namespace cc {

struct CompareThresholds {
    double fail = 1e-6;  // idiff's default
    double fail_percent = 0;
    double hard_fail = std::numeric_limits<double>::infinity();
    double warn = 1e-6;
    double warn_percent = 0;
    double hard_warn = std::numeric_limits<double>::infinity();
    long long allow_failures = 0;
};

enum class Verdict { kPass = 0, kWarn = 1, kFail = 2 };

struct CompareResult {
    double mean_error = 0, rms_error = 0, psnr = 0, max_error = 0;
    int max_x = 0, max_y = 0, max_channel = 0;
    long long n_warn = 0, n_fail = 0, n_pixels = 0;
    Verdict verdict = Verdict::kPass;

    double fail_fraction() const { return n_pixels ? double(n_fail) / double(n_pixels) : 0; }
    double warn_fraction() const { return n_pixels ? double(n_warn) / double(n_pixels) : 0; }
};

const char* verdict_name(Verdict v);

// Images must have the same size (the caller reports a mismatch, idiff's exit 3).
CompareResult compare_images(const Image& a, const Image& b, const CompareThresholds& t);

// Heat map of the per-pixel mean over channels of |A − B| through OpenImageIO's color_map
// ("inferno"), `full_scale` at the top of the colour map. Display-referred RGB in [0, 1].
Image difference_map(const Image& a, const Image& b, double full_scale);

// difference_map written as 8-bit PNG (or float EXR, by extension), atomically.
void write_difference_map(const Image& a, const Image& b, double full_scale,
                          const std::filesystem::path& file);

double max_value(const Image& image);

}  // namespace cc
