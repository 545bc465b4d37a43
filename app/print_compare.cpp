#include "app/print_compare.h"

#include <cstdio>

namespace cc::app {

void print_compare(const CompareResult& r, const CompareThresholds& t, const Image& a,
                   const Image& b) {
    const Rgb va = a.at(r.max_x, r.max_y), vb = b.at(r.max_x, r.max_y);
    std::printf("  Mean error = %.6g\n  RMS error = %.6g\n  Peak SNR = %.6g\n", r.mean_error,
                r.rms_error, r.psnr);
    std::printf(
        "  Max error  = %.6g @ (%d, %d, %c)  values are %.8g, %.8g, %.8g vs %.8g, %.8g, "
        "%.8g\n",
        r.max_error, r.max_x, r.max_y, "RGB"[r.max_channel % 3], va.r, va.g, va.b, vb.r, vb.g,
        vb.b);
    std::printf("  %lld pixels (%.3g%%) over warn %.6g\n", r.n_warn, 100 * r.warn_fraction(),
                t.warn);
    std::printf("  %lld pixels (%.3g%%) over fail %.6g\n", r.n_fail, 100 * r.fail_fraction(),
                t.fail);
    static const char* kWords[] = {"PASS", "WARNING", "FAILURE"};
    std::printf("%s\n", kWords[static_cast<int>(r.verdict)]);
}

}  // namespace cc::app
