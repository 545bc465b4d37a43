// The measured twins of the tests (harness/compare/measured_twin.h), each in a fresh folder, and
// the figures of a twin against its analytic scene and bound.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/atomic_file.h"
#include "core/sha256.h"
#include "engine/integrator.h"
#include "engine/merl_tabulation.h"
#include "harness/compare/measured_twin.h"
#include "scene/scene_loader.h"
#include "tests/harness/temp_dir.h"

namespace cc {

inline std::filesystem::path canonical_scene(const std::string& name) {
    return std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / (name + ".json");
}

// A twin in a fresh folder of its own, removed with it.
struct TestTwin : MeasuredTwin {
    test::TempDir dir;
};

inline std::unique_ptr<TestTwin> make_test_twin(
    const std::filesystem::path& analytic_file, const nlohmann::json& twin_json,
    const std::function<MerlTable(const Glossy&)>& table_of = [](const Glossy& g) {
        return tabulate(g);
    }) {
    auto twin = std::make_unique<TestTwin>();
    static_cast<MeasuredTwin&>(*twin) =
        make_measured_twin(analytic_file, twin_json, twin->dir.path(), table_of);
    // A canonical scene's twin takes the bound recorded with the references for its inputs
    // (read_twin_bound), as the report does: CTest measured.twin-bounds-current, the fixture these
    // tests require (tests/CMakeLists.txt), computes each recorded bound and holds it equal to
    // the recorded one bit for bit, so it is not computed once more per test. Other twins (a
    // lookup or a scene nothing records) compute theirs.
    for (const Material& m : twin->measured.materials) {
        if (!m.measured) continue;
        auto recorded = read_twin_bound(std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "references",
                                        analytic_file, m.measured->lookup, twin->subdivisions);
        if (recorded) twin->set_bound(std::move(*recorded));
        break;
    }
    return twin;
}

// Pixels (channels) where |measured − analytic| exceeds the bound plus one float step of the
// image's maximum (2⁻²³·max): the images are float32, and below that step lie the exponential
// tails of the lobes, which vary over orders of magnitude within a cell where the sampled second
// differences of the bound do not resolve them (largest such difference measured: 1.2e-26 of an
// image whose maximum is 4.9). The figures of the comparison.
struct BoundCheck {
    long long over = 0;
    double max_difference = 0, max_bound = 0, max_value = 0;
    double largest_share = 0;  // max |difference| / (bound + float step)
    double largest_over = 0;   // the largest |difference| among the values over the bound
};

inline BoundCheck check_bound(const Image& measured, const Image& analytic, const Image& bound) {
    BoundCheck c;
    for (std::size_t i = 0; i < measured.pixels.size(); ++i) {
        c.max_value = std::max({c.max_value, std::abs(double(analytic.pixels[i])),
                                std::abs(double(measured.pixels[i]))});
    }
    const double step = std::ldexp(c.max_value, -23);
    for (std::size_t i = 0; i < measured.pixels.size(); ++i) {
        const double d = std::abs(double(measured.pixels[i]) - analytic.pixels[i]);
        const double b = bound.pixels[i];
        c.max_difference = std::max(c.max_difference, d);
        c.max_bound = std::max(c.max_bound, b);
        if (b + step > 0) c.largest_share = std::max(c.largest_share, d / (b + step));
        if (d > b + step) {
            ++c.over;
            c.largest_over = std::max(c.largest_over, d);
        }
    }
    return c;
}

inline void print_bound_check(const char* label, const BoundCheck& c) {
    std::printf(
        "%s: max |tabulated - analytic| %.3g, max bound %.3g (%.3g of the image's maximum "
        "%.3g), largest difference/bound %.3f, %lld channel values over the bound (largest "
        "difference among them %.3g)\n",
        label, c.max_difference, c.max_bound, c.max_value > 0 ? c.max_bound / c.max_value : 0,
        c.max_value, c.largest_share, c.over, c.largest_over);
}

}  // namespace cc
