#pragma once

#include "harness/compare/compare.h"
#include "image/image.h"

namespace cc::app {

// idiff-style report: mean, RMS, PSNR, max error and its pixel, counts over warn and fail.
void print_compare(const CompareResult& r, const CompareThresholds& t, const Image& a,
                   const Image& b);

}  // namespace cc::app
