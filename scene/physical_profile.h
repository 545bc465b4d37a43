// The physical profile (docs/scene-format.md §1.7): whether a scene's model is one a physically
// based renderer shares, read from the features the validated model uses (scene_features.h). A
// scene is in the profile when every light is an emitter with inverse-square (or no, for
// directional and area lights) distance fall-off that casts shadows, every material an object uses
// is a sum of BRDF lobes and specular terms weighted by ⟨N·L⟩ (no ambient term, no highlight
// without ⟨N·L⟩), every interior absorbs by Beer–Lambert's law, and rays that miss see a world that
// lights what it is seen by.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace cc {

// What keeps the scene out of the physical profile, one sentence per cause, each opening with the
// id of its feature (scene/scene_features.h): "falloff.none: …", "lobe.phong: material 'white'
// without ⟨N·L⟩"; empty when the scene is in the profile.
std::vector<std::string> non_physical_features(const Scene& scene);

inline bool in_physical_profile(const Scene& scene) {
    return non_physical_features(scene).empty();
}

}  // namespace cc
