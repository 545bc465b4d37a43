#include "harness/attribution/attribution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cc {
namespace {

double excess_diff(const Image& a, const Image& b, double noise, double* max_error) {
    double s = 0, m = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const double d = std::abs(double(a.pixels[i]) - double(b.pixels[i]));
        s += std::max(0.0, d - noise);
        m = std::max(m, d);
    }
    if (max_error) *max_error = m;
    return s;
}

Image subtract(const Image& a, const Image& b) {
    Image out = a;
    for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] -= b.pixels[i];
    return out;
}

// What a difference of two variants adds, tested minus reference: (ta − tb) against (ra − rb),
// each a difference of two images, so twice the noise.
Share added_by(const std::string& part, const Image& ta, const Image& tb, const Image& ra,
               const Image& rb, double noise) {
    Share s{part, 0, 0};
    s.share = excess_diff(subtract(ta, tb), subtract(ra, rb), 2 * noise, &s.max_error);
    return s;
}

}  // namespace

void normalise_shares(std::vector<Share>& shares) {
    double total = 0;
    for (const auto& s : shares) total += s.share;
    for (auto& s : shares) s.share = total > 0 ? s.share / total : 0;
    std::sort(shares.begin(), shares.end(),
              [](const Share& a, const Share& b) { return a.share > b.share; });
}

bool belongs_to_no_light(const std::string& term) {
    return term == "mirror" || term == "transmission";
}

std::size_t attribution_runs(const Scene& scene, const Reproducible& reproducible) {
    return variant_scenes(attribution_variants(scene, reproducible)).size();
}

Attribution attribute(const Scene& scene, const VariantRender& under_test,
                      const ReferenceRender& reference, double noise,
                      const Reproducible& reproducible) {
    // Every variant first, so each renderer gets them in one call.
    const AttributionVariants v = attribution_variants(scene, reproducible);
    const std::vector<const Scene*> variants = variant_scenes(v);
    const std::vector<Image> refs = reference(variants);
    const std::vector<Image> tested = under_test(variants);
    Attribution a;
    for (std::size_t i = 0; i < v.parts.size(); ++i) {
        Share s{v.parts[i].name, 0, 0};
        s.share = excess_diff(tested[i], refs[i], noise, &s.max_error);
        (v.parts[i].by_light ? a.by_light : a.by_term).push_back(s);
    }
    std::size_t at = v.parts.size();
    for (const ShadowToggle& t : v.shadows) {
        // The light's difference = its shadows' + its difference with the shadows flipped.
        const std::size_t l = t.part;
        Share s = added_by(v.parts[l].name, tested[l], tested[at], refs[l], refs[at], noise);
        const double flipped = excess_diff(tested[at], refs[at], noise, nullptr);
        s.share = s.share + flipped > 0 ? s.share / (s.share + flipped) : 0;
        a.shadows.push_back(s);
        ++at;
    }
    const std::size_t full = at, opaque = v.transmission ? full + 1 : full;
    if (v.mirrors) {
        const std::size_t flat = opaque + 1;
        a.by_term.push_back(
            added_by("mirror", tested[opaque], tested[flat], refs[opaque], refs[flat], noise));
    }
    if (v.transmission) {
        a.by_term.push_back(added_by("transmission", tested[full], tested[opaque], refs[full],
                                     refs[opaque], noise));
    }
    normalise_shares(a.by_light);
    normalise_shares(a.by_term);
    return a;
}

Attribution attribute(const Scene& scene, const RenderOptions& engine,
                      const ReferenceRender& reference, double noise,
                      const Reproducible& reproducible) {
    const auto render_all = [&](const std::vector<const Scene*>& variants) {
        std::vector<Image> images;
        for (const Scene* s : variants) images.push_back(render(*s, engine));
        return images;
    };
    return attribute(scene, render_all, reference, noise, reproducible);
}

std::string Attribution::summary() const {
    if (by_term.empty() && by_light.empty()) return "no part of the model carries the difference";
    char buf[320];
    const Share& t = by_term.empty() ? Share{"?", 0, 0} : by_term.front();
    const Share& l = by_light.empty() ? Share{"?", 0, 0} : by_light.front();
    if (statistical) {
        std::snprintf(buf, sizeof buf,
                      "%s of %s (z = %.3g, %lld pixels failing by term; z = %.3g, %lld by light: "
                      "the variants' z-tests)",
                      t.part.c_str(), l.part.c_str(), t.z, t.failing_pixels, l.z, l.failing_pixels);
        return buf;
    }
    if (belongs_to_no_light(t.part)) {
        std::snprintf(buf, sizeof buf, "%s (%.0f%% of the difference by term)", t.part.c_str(),
                      100 * t.share);
        return buf;
    }
    const auto of_light = std::find_if(shadows.begin(), shadows.end(),
                                       [&](const Share& s) { return s.part == l.part; });
    if (of_light != shadows.end() && of_light->share > kShadowsCarry) {
        std::snprintf(buf, sizeof buf,
                      "shadows of %s (%.0f%% of the light's difference, %.0f%% of the difference "
                      "by light)",
                      l.part.c_str(), 100 * of_light->share, 100 * l.share);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%s of %s (%.0f%% of the difference by term, %.0f%% by light)",
                  t.part.c_str(), l.part.c_str(), 100 * t.share, 100 * l.share);
    return buf;
}

}  // namespace cc
