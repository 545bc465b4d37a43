// The measured twin of a canonical scene with isotropic glossy lobes: each lobe replaced by a
// measured lobe that reads a MERL table the engine tabulates from it (engine/merl_tabulation.h),
// the tables written beside the twin's scene file in a fresh folder; and the twin's tabulation
// bound, rendered by the engine through the same rays, lights and shadows.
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
#include "scene/scene_loader.h"
#include "tests/harness/temp_dir.h"

namespace cc {

inline std::filesystem::path canonical_scene(const std::string& name) {
    return std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / (name + ".json");
}

// The twin's scene file: the analytic scene at format 4, each glossy lobe of material M replaced
// by {"measured": {"file": "tables/M.binary", "lookup": lookup, "weight": the lobe's weight}};
// its meta keeps the description alone (no renderer references a measured material: the
// comparisons with Cycles are the tests' own, under the analytic scene's tolerance).
inline nlohmann::json measured_twin_json(const std::filesystem::path& analytic_file,
                                         const std::string& lookup) {
    nlohmann::json j = nlohmann::json::parse(read_file_bytes(analytic_file));
    j["crosscheck_scene"] = 4;
    j["meta"] = {{"description", "the measured twin of " + analytic_file.stem().string() +
                                     ": each glossy lobe read from a MERL table of itself (" +
                                     lookup + " lookup)"}};
    for (auto& [name, m] : j["materials"].items()) {
        if (!m.contains("glossy")) continue;
        m["measured"] = {{"file", "tables/" + name + ".binary"},
                         {"lookup", lookup},
                         {"weight", m["glossy"]["weight"]}};
        m.erase("glossy");
    }
    return j;
}

struct MeasuredTwin {
    testing::TempDir dir;
    Scene analytic;  // the canonical scene
    Scene measured;  // its twin, loaded from dir
    int subdivisions = 2;

    // The per-pixel bound B of |measured − analytic|, rendered on first use: the twin with each
    // measured lobe reading its bound table with the nearest lookup, the highlight term alone.
    const Image& bound() {
        if (!bound_) {
            Scene s = measured;
            for (std::size_t i = 0; i < s.materials.size(); ++i) {
                auto& me = s.materials[i].measured;
                if (!me) continue;
                const Glossy& g = *analytic.materials[i].glossy;
                me->table = std::make_shared<const MerlTable>(
                    tabulation_bound(g, tabulate(g), me->lookup, subdivisions));
                me->lookup = MeasuredLookup::kNearest;
            }
            RenderOptions o;
            o.terms = kTermHighlight;
            bound_ = render(s, o);
        }
        return *bound_;
    }

  private:
    std::optional<Image> bound_;
};

// `table_of` makes a lobe's table (tabulate, or a perturbed one for the discrimination checks);
// the bound is always the bound of the exact tabulation, for the lookup the twin names.
inline std::unique_ptr<MeasuredTwin> make_measured_twin(
    const std::filesystem::path& analytic_file, const nlohmann::json& twin_json,
    const std::function<MerlTable(const Glossy&)>& table_of = [](const Glossy& g) {
        return tabulate(g);
    }) {
    auto twin = std::make_unique<MeasuredTwin>();
    twin->analytic = load_scene(analytic_file);
    std::filesystem::create_directories(twin->dir.path() / "tables");
    const std::filesystem::path file = twin->dir.path() / analytic_file.filename();
    for (const Material& m : twin->analytic.materials) {
        if (m.glossy) {
            write_merl_table(table_of(*m.glossy),
                             twin->dir.path() / "tables" / (m.name + ".binary"));
        }
    }
    write_text_file(file, twin_json.dump(2));
    twin->measured = load_scene(file);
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
