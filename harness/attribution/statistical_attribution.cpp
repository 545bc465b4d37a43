#include "harness/attribution/statistical_attribution.h"

#include <algorithm>
#include <cmath>

#include "scene/scene_writer.h"

namespace cc {

bool same_scene(const Scene& a, const Scene& b) {
    return scene_json(a) == scene_json(b);
}

std::vector<const Scene*> sampled_variants(const AttributionVariants& variants) {
    std::vector<const Scene*> out;
    for (const auto& p : variants.parts) {
        const bool seen = std::any_of(out.begin(), out.end(),
                                      [&](const Scene* s) { return same_scene(*s, p.variant); });
        if (!seen) out.push_back(&p.variant);
    }
    return out;
}

Attribution attribute_statistically(const Scene& scene, const SampledRender& under_test,
                                    const SampledRender& reference) {
    const AttributionVariants v = attribution_variants(scene);
    const std::vector<const Scene*> distinct = sampled_variants(v);
    const std::vector<MeanVariance> refs = reference(distinct);
    const std::vector<MeanVariance> tested = under_test(distinct);
    Attribution a;
    a.statistical = true;
    for (const auto& p : v.parts) {
        const auto i = static_cast<std::size_t>(
            std::find_if(distinct.begin(), distinct.end(),
                         [&](const Scene* s) { return same_scene(*s, p.variant); }) -
            distinct.begin());
        const ZTestResult z =
            z_test(tested[i].mean, tested[i].variance, refs[i].mean, refs[i].variance);
        Share s{p.name, std::abs(z.global_z), 0};
        s.z = z.global_z;
        s.failing_pixels = z.failing_pixels;
        for (std::size_t k = 0; k < tested[i].mean.pixels.size(); ++k) {
            s.max_error = std::max(
                s.max_error, std::abs(double(tested[i].mean.pixels[k]) - refs[i].mean.pixels[k]));
        }
        (p.by_light ? a.by_light : a.by_term).push_back(s);
    }
    normalise_shares(a.by_light);
    normalise_shares(a.by_term);
    return a;
}

}  // namespace cc
