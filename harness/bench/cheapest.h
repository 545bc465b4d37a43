// The cheapest engine setting of a scene that meets its own tolerance (harness/bench/tolerance.h),
// and what the scene's stated setting spends beyond it (docs/performance.md §8). Chosen from the
// recorded points alone, so the bench and the report (from bench.json) say the same.
//   cheapest: among the settings a scene can state (engine points with Embree's ROBUST flag on,
//   the engine's default: the flag is the engine's, not the scene's), the one within the
//   tolerance with the smallest median time;
//   the stated setting is "the cheapest" when it is within and not measurably slower (its fastest
//   run no slower than the cheapest's slowest: the two time ranges overlap), "costlier" when it is
//   within but slower (the scene then states why in meta.setting_reason), "misses" when it is not
//   within the scene's own tolerance.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/point.h"

namespace cc {

enum class StatedVerdict { kCheapest, kCostlier, kMisses, kNoneWithin, kNoStated, kNoTolerance };

// "cheapest", "costlier", "misses", "none within", "no stated point", "no tolerance".
std::string stated_verdict_name(StatedVerdict verdict);
// Throws std::invalid_argument for another name.
StatedVerdict stated_verdict_from_name(const std::string& name);

struct BenchChoice {
    std::string scene;
    std::string criterion;     // criterion_name(): "per pixel", "z-test" or "none"
    std::string tolerance;     // BenchTolerance::description
    double tolerance_rms = 0;  // the chart's line (0: none)
    // What the tolerance's errors (the points' scene_rms, the RMS below) are measured against,
    // e.g. "the committed povray reference"; empty: the converged reference (rms_error).
    std::string against;
    std::string reason;    // the scene's meta.setting_reason, or empty
    bool found = false;    // some engine point is within the tolerance
    std::string cheapest;  // its config
    double cheapest_seconds = 0, cheapest_rms = 0;
    bool has_stated = false;
    std::string stated;  // the stated point's config
    double stated_seconds = 0, stated_rms = 0;
    bool stated_within = false;
    double factor = 0;  // stated_seconds / cheapest_seconds (0 when either is missing)
    StatedVerdict verdict = StatedVerdict::kNoTolerance;

    // A costlier stated setting with no reason in the scene's meta.
    bool needs_reason() const { return verdict == StatedVerdict::kCostlier && reason.empty(); }
    // One line: "cheapest within: CONFIG, T s (RMS E); stated: …".
    std::string summary() const;
};

// Whether a point is a setting the scene can state: an engine point ("engine",
// "engine-tessellation") whose config does not switch Embree's ROBUST flag off.
bool scene_can_state(const BenchPoint& point);

// From the points of `scene` (others are ignored) that the scene can state, with
// within_tolerance and stated as measured. The RMS figures are the points' scene_rms when
// `against` is given, else their rms_error.
BenchChoice choose_cheapest(const std::string& scene, const std::vector<BenchPoint>& points,
                            const std::string& criterion, const std::string& tolerance,
                            double tolerance_rms, const std::string& reason,
                            const std::string& against = "");

}  // namespace cc
