#include "harness/bench/cheapest.h"

#include <cstdio>
#include <stdexcept>

namespace cc {
namespace {

constexpr const char* kVerdictNames[] = {"cheapest",    "costlier",        "misses",
                                         "none within", "no stated point", "no tolerance"};

std::string seconds_and_rms(double seconds, double rms) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g s (RMS %.3g)", seconds, rms);
    return buf;
}

}  // namespace

bool scene_can_state(const BenchPoint& b) {
    return b.method.rfind("engine", 0) == 0 && b.config.find("robust off") == std::string::npos;
}

std::string stated_verdict_name(StatedVerdict verdict) {
    return kVerdictNames[static_cast<int>(verdict)];
}

StatedVerdict stated_verdict_from_name(const std::string& name) {
    for (int i = 0; i < static_cast<int>(std::size(kVerdictNames)); ++i) {
        if (name == kVerdictNames[i]) return static_cast<StatedVerdict>(i);
    }
    throw std::invalid_argument("unknown verdict \"" + name + "\"");
}

std::string BenchChoice::summary() const {
    std::string s = found ? "cheapest within: " + cheapest + ", " +
                                seconds_and_rms(cheapest_seconds, cheapest_rms)
                          : std::string("no engine setting within the tolerance");
    if (has_stated) {
        s += "; stated: " + stated + ", " + seconds_and_rms(stated_seconds, stated_rms);
        if (factor > 0) {
            char buf[48];
            std::snprintf(buf, sizeof buf, ", %.3gx the cheapest's time", factor);
            s += buf;
        }
    }
    s += ": " + stated_verdict_name(verdict);
    if (!reason.empty()) s += " (" + reason + ")";
    return s;
}

BenchChoice choose_cheapest(const std::string& scene, const std::vector<BenchPoint>& points,
                            const std::string& criterion, const std::string& tolerance,
                            double tolerance_rms, const std::string& reason,
                            const std::string& against) {
    BenchChoice c;
    c.scene = scene;
    c.criterion = criterion;
    c.tolerance = tolerance;
    c.tolerance_rms = tolerance_rms;
    c.reason = reason;
    c.against = against;
    const auto error = [&](const BenchPoint& b) {
        return against.empty() ? b.rms_error : b.scene_rms;
    };
    const BenchPoint* best = nullptr;
    const BenchPoint* stated = nullptr;
    for (const BenchPoint& b : points) {
        if (b.scene != scene || !scene_can_state(b)) continue;
        if (b.stated && !stated) stated = &b;
        if (b.within_tolerance && (!best || b.median_seconds < best->median_seconds)) best = &b;
    }
    if (best) {
        c.found = true;
        c.cheapest = best->config;
        c.cheapest_seconds = best->median_seconds;
        c.cheapest_rms = error(*best);
    }
    if (stated) {
        c.has_stated = true;
        c.stated = stated->config;
        c.stated_seconds = stated->median_seconds;
        c.stated_rms = error(*stated);
        c.stated_within = stated->within_tolerance;
        if (best && best->median_seconds > 0)
            c.factor = stated->median_seconds / best->median_seconds;
    }
    if (criterion == "none") {
        c.verdict = StatedVerdict::kNoTolerance;
    } else if (!best) {
        c.verdict = StatedVerdict::kNoneWithin;
    } else if (!stated) {
        c.verdict = StatedVerdict::kNoStated;
    } else if (!stated->within_tolerance) {
        c.verdict = StatedVerdict::kMisses;
    } else if (stated == best || stated->min_seconds <= best->max_seconds) {
        c.verdict = StatedVerdict::kCheapest;
    } else {
        c.verdict = StatedVerdict::kCostlier;
    }
    return c;
}

}  // namespace cc
