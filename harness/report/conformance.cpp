#include "harness/report/conformance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "scene/scene_features.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

// What one comparison showed.
enum class Verdict {
    kAgrees,    // pass or warn
    kIsolated,  // failed only by isolated pixels: the rest is within the tolerance
    kDiffers,   // a systematic difference, attributed to a part of the model
    kDeclined,  // not supported
    kError,     // missing, error, or not measured
};

struct Row {
    const ReportEntry* entry;
    FeatureSet features;
    Verdict verdict;
    std::vector<Feature> cause_features;  // kDiffers: the features the attribution names
    std::string cause;                    // kDiffers: "mirror", "diffuse of light 'key'"
    std::vector<std::string> clauses;     // kDeclined: the renderer's reasons
};

constexpr std::string_view kDeclinedPrefix = "not supported by the renderer under test: ";

std::vector<std::string> split_clauses(std::string_view text) {
    if (text.substr(0, kDeclinedPrefix.size()) == kDeclinedPrefix) {
        text.remove_prefix(kDeclinedPrefix.size());
    }
    std::vector<std::string> out;
    while (!text.empty()) {
        const std::size_t at = text.find("; ");
        out.emplace_back(text.substr(0, at));
        if (at == std::string_view::npos) break;
        text.remove_prefix(at + 2);
    }
    return out;
}

// "light 'key'" -> "key".
std::optional<std::string> light_name(const std::string& part) {
    const std::size_t a = part.find("light '");
    if (a == std::string::npos) return std::nullopt;
    const std::size_t b = part.rfind('\'');
    if (b <= a + 7) return std::nullopt;
    return part.substr(a + 7, b - a - 7);
}

const nlohmann::json* top_share(const ReportEntry& e, const char* kind) {
    const auto& d = e.attribution_detail;
    if (!d.is_object() || !d.contains(kind) || !d[kind].is_array() || d[kind].empty()) {
        return nullptr;
    }
    return &d[kind][0];
}

constexpr std::string_view kShadowsOf = "shadows of light '";

bool names_shadows(const ReportEntry& e) {
    return e.attribution.rfind(kShadowsOf, 0) == 0;
}

// The features a failing row's attribution names (harness/attribution): the shadows of a light
// when they carry most of its difference (the light's shadows setting), else the largest term.
std::vector<Feature> cause_features(const ReportEntry& e, const Scene& scene,
                                    const FeatureSet& features) {
    const nlohmann::json* term = top_share(e, "by_term");
    if (!term && !names_shadows(e)) return {};
    const std::string part = names_shadows(e) ? e.attribution.substr(0, e.attribution.find(" ("))
                                              : (*term)["part"].get<std::string>();
    std::vector<Feature> out;
    const auto add_if_used = [&](Feature f) {
        if (features.has(f)) out.push_back(f);
    };
    if (part.rfind("shadows", 0) == 0) {
        std::optional<std::string> name = light_name(part);
        if (!name) {
            if (const nlohmann::json* light = top_share(e, "by_light")) {
                name = light_name((*light)["part"].get<std::string>());
            }
        }
        for (const Light& l : scene.lights) {
            if (name && l.name == *name)
                out.push_back(l.shadows ? Feature::kShadowsOn : Feature::kShadowsOff);
        }
    } else if (part == "diffuse") {
        add_if_used(Feature::kDiffuse);
    } else if (part == "highlight") {
        for (Feature f : {Feature::kPhong, Feature::kBlinnPhong, Feature::kGgx, Feature::kBeckmann,
                          Feature::kAshikhminShirley, Feature::kWard, Feature::kMeasured}) {
            add_if_used(f);
        }
    } else if (part == "mirror") {
        add_if_used(Feature::kMirror);
        add_if_used(Feature::kFresnelMirror);
    } else if (part == "ambient") {
        add_if_used(Feature::kAmbient);
    } else if (part == "background") {
        add_if_used(Feature::kBackground);
    } else if (part == "transmission") {
        add_if_used(Feature::kTransparency);
    }
    return out;
}

// "mirror (90% of the difference by term); from 4 extra runs …" -> "mirror"; with the
// attribution's measured factor where one scale explains the difference.
std::string cause_text(const ReportEntry& e) {
    std::string cause = e.attribution.substr(0, e.attribution.find(" ("));
    if (cause.empty()) cause = "unattributed difference";
    if (const nlohmann::json* term = top_share(e, "by_term"); term && !names_shadows(e)) {
        if (term->contains("factor") && term->contains("factor_explains") &&
            (*term)["factor"].is_number() && (*term)["factor_explains"].is_number() &&
            (*term)["factor_explains"].get<double>() >= 0.9) {
            char buf[96];
            std::snprintf(buf, sizeof buf, ", ×%.4g (explains %.0f %%)",
                          (*term)["factor"].get<double>(),
                          100 * (*term)["factor_explains"].get<double>());
            cause += buf;
        }
    }
    return cause;
}

// Failed only by isolated pixels: the other pixels over the threshold are within the
// percentage, and none of them is over the hard bound.
bool isolated_only(const ReportEntry& e) {
    if (e.outliers.isolated == 0) return false;
    const double allowed = e.thresholds.fail_percent / 100 * double(e.metrics.n_pixels);
    return double(e.outliers.systematic) <= allowed &&
           e.outliers.elsewhere_max_error <= e.thresholds.hard_fail;
}

Row classify(const ReportEntry& e, const Scene& scene) {
    Row r{&e, scene_features(scene), Verdict::kError, {}, {}, {}};
    if (e.status == "not-supported") {
        r.verdict = Verdict::kDeclined;
        r.clauses = split_clauses(e.message);
    } else if (e.status == "pass" || e.status == "warn") {
        r.verdict = Verdict::kAgrees;
    } else if (e.status == "fail" && e.measured) {
        r.verdict = isolated_only(e) ? Verdict::kIsolated : Verdict::kDiffers;
        r.cause_features = cause_features(e, scene, r.features);
        r.cause = cause_text(e);
    }
    return r;
}

std::string md(std::string s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

std::string comparison(const Row& r) {
    return r.entry->scene + " vs " + r.entry->renderer;
}

// The reason the renderer gave in the most of the declined scenes that use the feature, the one
// it gave least elsewhere on a tie; `exclusive` when it gave it in no scene without the feature
// (the reason is the feature's own, not another feature of the same scenes).
struct Reason {
    std::string text;
    bool exclusive = false;
};

Reason shared_reason(const std::vector<Row>& rows, Feature f) {
    std::map<std::string, std::pair<int, int>> count;  // clause -> (with f, without f)
    for (const Row& r : rows) {
        if (r.verdict != Verdict::kDeclined) continue;
        for (const std::string& c : r.clauses) {
            auto& n = count[c];
            (r.features.has(f) ? n.first : n.second) += 1;
        }
    }
    Reason best;
    std::pair<int, int> best_n{-1, 0};
    for (const auto& [clause, n] : count) {
        if (n.first > best_n.first || (n.first == best_n.first && n.second < best_n.second)) {
            best = {clause, n.second == 0};
            best_n = n;
        }
    }
    return best;
}

std::string cell(const std::vector<Row>& rows, Feature f) {
    std::vector<const Row*> using_f, differs, agrees, isolated, declined, other;
    for (const Row& r : rows) {
        if (!r.features.has(f)) continue;
        using_f.push_back(&r);
        switch (r.verdict) {
            case Verdict::kAgrees:
                agrees.push_back(&r);
                break;
            case Verdict::kIsolated:
                isolated.push_back(&r);
                break;
            case Verdict::kDeclined:
                declined.push_back(&r);
                break;
            case Verdict::kDiffers:
                (std::find(r.cause_features.begin(), r.cause_features.end(), f) !=
                         r.cause_features.end()
                     ? differs
                     : other)
                    .push_back(&r);
                break;
            case Verdict::kError:
                other.push_back(&r);
                break;
        }
    }
    if (using_f.empty()) return "—";
    const std::size_t rendered = using_f.size() - declined.size();
    std::ostringstream s;
    if (!differs.empty()) {
        s << "**differs**: " << differs.front()->cause << " (" << comparison(*differs.front());
        if (differs.size() > 1) s << ", and " << differs.size() - 1 << " more";
        s << ")";
        if (!agrees.empty()) s << "; agrees in " << agrees.size() << " of " << rendered;
    } else if (!agrees.empty() || !isolated.empty()) {
        s << "**agrees** (" << agrees.size() + isolated.size() << " of " << rendered << ")";
        for (const Row* r : isolated) {
            s << "; " << comparison(*r) << " apart from " << r->entry->outliers.isolated
              << " isolated pixel" << (r->entry->outliers.isolated == 1 ? "" : "s");
        }
    } else if (rendered > 0) {
        const Row& r = *other.front();
        s << "**not shown**: its scenes differ in another part ("
          << (r.verdict == Verdict::kError ? "error" : r.cause) << ", " << comparison(r) << ")";
    } else if (const Reason reason = shared_reason(rows, f); reason.exclusive) {
        s << "**not supported**: " << reason.text;
    } else {
        s << "**not tested**: its scenes are declined (" << reason.text << ")";
    }
    if (!declined.empty() && rendered > 0) s << "; " << declined.size() << " declined";
    return md(s.str());
}

}  // namespace

std::string conformance_markdown(const std::vector<ConformanceRun>& runs,
                                 const std::string& command) {
    std::map<std::string, Scene> scenes;
    std::vector<std::vector<Row>> rows(runs.size());
    FeatureSet used;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        for (const ReportEntry& e : runs[i].entries) {
            auto it = scenes.find(e.scene_file);
            if (it == scenes.end())
                it = scenes.emplace(e.scene_file, load_scene(e.scene_file)).first;
            rows[i].push_back(classify(e, it->second));
            for (Feature f : rows[i].back().features.list()) used.add(f);
        }
    }
    std::ostringstream m;
    m << "# Conformance of the renderers under test\n\n"
      << "Made by `" << command << "` from the runs of `ctest -L conformance`, each `crosscheck "
      << "report --renderer-command` over the suite with one renderer in the engine's place "
      << "([testing-your-renderer.md](testing-your-renderer.md)). Not edited by hand: the CTest "
      << "`conformance.table` fails when this file differs from what the runs give.\n\n";
    m << "| renderer | comparisons | pass | warn | fail | not supported | error |\n"
      << "|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < runs.size(); ++i) {
        std::map<std::string, int> n;
        for (const ReportEntry& e : runs[i].entries) ++n[e.status];
        m << "| " << runs[i].renderer << " | " << runs[i].entries.size() << " | " << n["pass"]
          << " | " << n["warn"] << " | " << n["fail"] << " | " << n["not-supported"] << " | "
          << n["error"] + n["missing"] << " |\n";
    }
    m << "\nEach cell is what the renderer's images showed for the feature, over the "
         "comparisons of the scenes that use it (scene/scene_features.h):\n\n"
      << "- **differs**: a failing comparison's difference is attributed to it (the largest "
         "part by term of the attribution, from the renderer's runs of the variant scenes), "
         "with the factor that scales the reference's part onto the renderer's where one "
         "explains at least 90 % of it;\n"
      << "- **agrees**: a comparison of a scene using it is within the scene's tolerance (a "
         "failure by isolated pixels alone, the rest within it, is named);\n"
      << "- **not shown**: its scenes were rendered but each differs in another part;\n"
      << "- **not supported**: the renderer declined every scene using it, with the reason "
         "those scenes share and no other scene was given;\n"
      << "- **not tested**: the renderer declined every scene using it for a reason it gave "
         "other scenes too (another feature of those scenes);\n"
      << "- —: no scene of its run uses it.\n\n";
    m << "| feature |";
    for (const ConformanceRun& r : runs) m << " " << r.renderer << " |";
    m << "\n|---|";
    for (std::size_t i = 0; i < runs.size(); ++i) m << "---|";
    m << "\n";
    for (const FeatureInfo& info : feature_table()) {
        if (!used.has(info.feature)) continue;
        m << "| [" << info.title << "](scene-format.md#" << info.section << ") `" << info.id
          << "` |";
        for (const auto& r : rows) m << " " << cell(r, info.feature) << " |";
        m << "\n";
    }
    return m.str();
}

}  // namespace cc
