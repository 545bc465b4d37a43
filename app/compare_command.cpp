#include "app/compare_command.h"

#include <cstdio>
#include <memory>
#include <utility>

#include "app/exit_codes.h"
#include "app/image_option.h"
#include "app/number_option.h"
#include "app/print_compare.h"
#include "harness/compare/compare.h"
#include "harness/compare/image_algorithms.h"
#include "image/image_limits.h"

namespace cc::app {
namespace {

constexpr int kExitSizeMismatch = 3;
constexpr int kExitFileError = 4;

struct CompareArgs {
    std::string a, b, diff;
    CompareThresholds t;
};

void run_compare(const CompareArgs& args) {
    Image a, b;
    try {
        a = image_algorithms().read_any_image(args.a);
        b = image_algorithms().read_any_image(args.b);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "crosscheck compare: error: %s\n", e.what());
        throw ExitWith{kExitFileError};
    }
    std::printf("Comparing \"%s\" and \"%s\"\n", args.a.c_str(), args.b.c_str());
    if (a.width != b.width || a.height != b.height) {
        std::printf("  size mismatch: %dx%d vs %dx%d\nFAILURE\n", a.width, a.height, b.width,
                    b.height);
        throw ExitWith{kExitSizeMismatch};
    }
    // A NaN or infinite value fails whatever the other image holds there (NaN against NaN, Inf
    // against Inf alike): neither is a radiance two renderers can agree on.
    for (const auto& [file, image] : {std::pair{&args.a, &a}, std::pair{&args.b, &b}}) {
        try {
            require_finite_pixels(*file, *image);
        } catch (const NonFinitePixel& e) {
            std::printf("  %s\nFAILURE\n", e.what());
            throw ExitWith{static_cast<int>(Verdict::kFail)};
        }
    }
    const CompareResult r = compare_images(a, b, args.t);
    print_compare(r, args.t, a, b);
    if (!args.diff.empty()) {
        write_difference_map(a, b, args.t.fail > 0 ? args.t.fail * 4 : r.max_error, args.diff);
    }
    throw ExitWith{static_cast<int>(r.verdict)};
}

}  // namespace

void add_compare_command(CLI::App& app) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand(
        "compare",
        "Compare two images per pixel (idiff semantics; exit 0 pass, 1 warn, 2 fail, "
        "3 size mismatch, 4 file error)");
    cmd->add_option("a", args->a, "First image (e.g. the engine's)")->required();
    cmd->add_option("b", args->b, "Second image (e.g. the reference)")->required();
    cmd->add_option("--fail", args->t.fail, "Per-channel fail threshold (default 1e-6)")
        ->check(finite_number(0));
    cmd->add_option("--fail-percent", args->t.fail_percent,
                    "Percent of pixels allowed over --fail (default 0)")
        ->check(percentage());
    cmd->add_option("--hard-fail", args->t.hard_fail,
                    "Fail if any pixel differs by more (default: no limit)")
        ->check(finite_number(0));
    cmd->add_option("--warn", args->t.warn, "Per-channel warn threshold (default 1e-6)")
        ->check(finite_number(0));
    cmd->add_option("--warn-percent", args->t.warn_percent,
                    "Percent of pixels allowed over --warn (default 0)")
        ->check(percentage());
    cmd->add_option("--hard-warn", args->t.hard_warn,
                    "Warn if any pixel differs by more (default: no limit)")
        ->check(finite_number(0));
    cmd->add_option("--allow-failures", args->t.allow_failures,
                    "Pass if at most this many pixels fail (default 0)")
        ->check(non_negative_integer());
    cmd->add_option("--diff", args->diff, "Write a heat map of |A-B| (PNG or EXR)")
        ->check(writable_image());
    cmd->callback([args] { run_compare(*args); });
}

}  // namespace cc::app
