#include "scene/physical_profile.h"

#include <cstdio>
#include <set>
#include <variant>

#include "scene/scene_features.h"

namespace cc {
// Named, not anonymous: a unity build may join this file with others of the same helpers.
namespace physical_profile_impl {

// A feature that alone keeps a scene out (scene_features.h), and why.
struct Rule {
    Feature feature;
    const char* why;
};

constexpr Rule kRules[] = {
    {Feature::kFalloffNone, "a positional light that does not fall off, not 1/d²"},
    {Feature::kFalloffPovrayFade, "POV-Ray's fade, not 1/d²"},
    {Feature::kLightGridArea, "shaded from its centre, only its shadows spread"},
    {Feature::kShadowsOff,
     "a light that casts no shadows (a physical emitter's visibility is "
     "not a switch)"},
    {Feature::kAmbient, "light from nowhere, in place of the indirect light"},
    {Feature::kFadeRational, "POV-Ray's rational fade, not Beer–Lambert absorption"},
};

std::string id_of(Feature f) {
    return std::string(feature_info(f).id);
}

// POV-Ray's spot profile at tightness 0 is the smooth step in cosine between its cone angles,
// the cone of three.js's SpotLight (smoothstep(coneCos, penumbraCos, cos)) and of pbrt-v4's
// spot light; c^tightness is POV-Ray's own. The features say only that the profile is used.
void check_tightness(const Scene& scene, std::vector<std::string>& out) {
    for (const Light& light : scene.lights) {
        const auto* spot = std::get_if<SpotLight>(&light.kind);
        const auto* povray = spot ? std::get_if<PovraySpotProfile>(&spot->profile) : nullptr;
        if (!povray || povray->tightness == 0) continue;
        char t[32];
        std::snprintf(t, sizeof t, "%g", povray->tightness);
        out.push_back(id_of(Feature::kSpotPovray) + ": light '" + light.name + "' at tightness " +
                      t + ", not 0");
    }
}

// A highlight ⟨N·L⟩ does not weigh, on a material an object uses. The features say only whether
// some highlight is weighted, not whether every one is.
void check_highlights(const Scene& scene, std::vector<std::string>& out) {
    std::set<int> used;
    for (const Object& o : scene.objects) used.insert(o.material);
    for (int i : used) {
        const Material& m = scene.materials[i];
        if (!m.highlight || m.highlight->times_n_dot_l) continue;
        const Feature f =
            m.highlight->model == HighlightModel::kPhong ? Feature::kPhong : Feature::kBlinnPhong;
        out.push_back(id_of(f) + ": material '" + m.name + "' without ⟨N·L⟩");
    }
}

}  // namespace physical_profile_impl

std::vector<std::string> non_physical_features(const Scene& scene) {
    using namespace physical_profile_impl;
    const FeatureSet features = scene_features(scene);
    std::vector<std::string> out;
    for (const Rule& rule : kRules) {
        if (features.has(rule.feature)) out.push_back(id_of(rule.feature) + ": " + rule.why);
    }
    if (features.has(Feature::kSpotPovray)) check_tightness(scene, out);
    if (features.has(Feature::kPhong) || features.has(Feature::kBlinnPhong)) {
        check_highlights(scene, out);
    }
    // A world a physically based renderer has: black, the radiance that lights the paths under
    // global illumination, or beside an environment hidden from the camera what camera rays see.
    if (features.has(Feature::kBackground) && !features.has(Feature::kGlobalIllumination) &&
        !features.has(Feature::kEnvironmentHidden)) {
        out.push_back(id_of(Feature::kBackground) + ": a colour rays see that lights no surface");
    }
    return out;
}

}  // namespace cc
