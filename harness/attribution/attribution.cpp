#include "harness/attribution/attribution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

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

void fit_factor(const Image& tested, const Image& reference, Share& share) {
    double tr = 0, rr = 0;
    for (std::size_t i = 0; i < tested.pixels.size(); ++i) {
        tr += double(tested.pixels[i]) * double(reference.pixels[i]);
        rr += double(reference.pixels[i]) * double(reference.pixels[i]);
    }
    if (rr <= 0) return;
    share.factor = tr / rr;
    double scaled = 0, whole = 0;
    for (std::size_t i = 0; i < tested.pixels.size(); ++i) {
        const double t = tested.pixels[i], r = reference.pixels[i];
        scaled += (t - share.factor * r) * (t - share.factor * r);
        whole += (t - r) * (t - r);
    }
    share.factor_explains = whole > 0 ? 1 - scaled / whole : 0;
}

Image subtract(const Image& a, const Image& b) {
    Image out = a;
    for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] -= b.pixels[i];
    return out;
}

// Scene variants that keep one part of the image. Each is a valid scene of the same model.
Scene only_light(const Scene& s, std::size_t light) {
    Scene v = s;
    v.lights = {s.lights[light]};
    v.ambient_light.reset();
    v.background.reset();
    for (auto& m : v.materials) m.ambient.reset();
    return v;
}

Scene only_ambient(const Scene& s, bool keep_mirror) {
    Scene v = s;
    v.lights.clear();
    v.background.reset();
    for (auto& m : v.materials) {
        m.diffuse.reset();
        m.highlight.reset();
        m.glossy.reset();
        m.measured.reset();
        if (!keep_mirror) m.mirror.reset();
    }
    return v;
}

Scene only_background(const Scene& s, bool keep_mirror) {
    Scene v = only_ambient(s, keep_mirror);
    v.ambient_light.reset();
    for (auto& m : v.materials) m.ambient.reset();
    v.background = s.background;
    return v;
}

Scene without_mirrors(const Scene& s) {
    Scene v = s;
    for (auto& m : v.materials) m.mirror.reset();
    return v;
}

Scene only_term(const Scene& s, unsigned term) {
    Scene v = without_mirrors(s);
    v.background.reset();
    for (auto& m : v.materials) {
        if (!(term & kTermAmbient)) m.ambient.reset();
        if (!(term & kTermDiffuse)) m.diffuse.reset();
        if (!(term & kTermHighlight)) {
            m.highlight.reset();
            m.glossy.reset();
            m.measured.reset();
        }
    }
    if (!(term & kTermAmbient)) v.ambient_light.reset();
    return v;
}

bool any(const Scene& s, auto member) {
    return std::any_of(s.materials.begin(), s.materials.end(),
                       [&](const Material& m) { return (m.*member).has_value(); });
}

void normalise(std::vector<Share>& shares) {
    double total = 0;
    for (const auto& s : shares) total += s.share;
    for (auto& s : shares) s.share = total > 0 ? s.share / total : 0;
    std::sort(shares.begin(), shares.end(),
              [](const Share& a, const Share& b) { return a.share > b.share; });
}

// The variant scenes of attribution, in the order they are rendered: the parts, then (with
// mirrors) the scene and the scene without its mirrors.
struct Part {
    bool by_light;
    std::string name;
    Scene variant;
};

struct Variants {
    std::vector<Part> parts;
    std::optional<Scene> flat;  // the scene without mirrors, when it has any
};

Variants variants_of(const Scene& scene) {
    Variants v;
    auto& parts = v.parts;
    for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        parts.push_back({true, "light '" + scene.lights[l].name + "'", only_light(scene, l)});
    }
    if (scene.ambient_light && any(scene, &Material::ambient)) {
        parts.push_back({true, "ambient", only_ambient(scene, true)});
        parts.push_back({false, "ambient", only_term(scene, kTermAmbient)});
    }
    if (scene.background) {
        parts.push_back({true, "background", only_background(scene, true)});
        parts.push_back({false, "background", only_background(scene, false)});
    }
    if (any(scene, &Material::diffuse)) {
        parts.push_back({false, "diffuse", only_term(scene, kTermDiffuse)});
    }
    if (any(scene, &Material::highlight) || any(scene, &Material::glossy) ||
        any(scene, &Material::measured)) {
        parts.push_back({false, "highlight", only_term(scene, kTermHighlight)});
    }
    if (any(scene, &Material::mirror)) v.flat = without_mirrors(scene);
    return v;
}

}  // namespace

bool belongs_to_no_light(const std::string& term) {
    return term == "mirror";
}

std::size_t attribution_runs(const Scene& scene) {
    const Variants v = variants_of(scene);
    return v.parts.size() + (v.flat ? 2 : 0);
}

Attribution attribute(const Scene& scene, const VariantRender& under_test,
                      const ReferenceRender& reference, double noise) {
    // Every variant first, so each renderer gets them in one call.
    const Variants v = variants_of(scene);
    std::vector<const Scene*> variants;
    for (const Part& p : v.parts) variants.push_back(&p.variant);
    if (v.flat) {
        variants.push_back(&scene);
        variants.push_back(&*v.flat);
    }
    const std::vector<Image> refs = reference(variants);
    const std::vector<Image> tested = under_test(variants);
    Attribution a;
    for (std::size_t i = 0; i < v.parts.size(); ++i) {
        Share s{v.parts[i].name, 0, 0};
        s.share = excess_diff(tested[i], refs[i], noise, &s.max_error);
        fit_factor(tested[i], refs[i], s);
        (v.parts[i].by_light ? a.by_light : a.by_term).push_back(s);
    }
    if (v.flat) {
        // The mirror term is what the mirrors add: (full − no mirrors), tested minus reference.
        const std::size_t n = v.parts.size();
        const Image e = subtract(tested[n], tested[n + 1]);
        const Image r = subtract(refs[n], refs[n + 1]);
        Share s{"mirror", 0, 0};
        s.share = excess_diff(e, r, 2 * noise, &s.max_error);
        fit_factor(e, r, s);
        a.by_term.push_back(s);
    }
    normalise(a.by_light);
    normalise(a.by_term);
    return a;
}

Attribution attribute(const Scene& scene, const RenderOptions& engine,
                      const ReferenceRender& reference, double noise) {
    const auto render_all = [&](const std::vector<const Scene*>& variants) {
        std::vector<Image> images;
        for (const Scene* s : variants) images.push_back(render(*s, engine));
        return images;
    };
    return attribute(scene, render_all, reference, noise);
}

std::string Attribution::summary() const {
    if (by_term.empty() && by_light.empty()) return "no part of the model carries the difference";
    char buf[256];
    const Share& t = by_term.empty() ? Share{"?", 0, 0} : by_term.front();
    const Share& l = by_light.empty() ? Share{"?", 0, 0} : by_light.front();
    if (belongs_to_no_light(t.part)) {
        std::snprintf(buf, sizeof buf, "%s (%.0f%% of the difference by term)", t.part.c_str(),
                      100 * t.share);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%s of %s (%.0f%% of the difference by term, %.0f%% by light)",
                  t.part.c_str(), l.part.c_str(), 100 * t.share, 100 * l.share);
    return buf;
}

}  // namespace cc
