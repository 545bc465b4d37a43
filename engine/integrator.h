// Whitted-style local illumination (the lecture's model, with POV-Ray's rules where it has one):
//   I = ρa·Ia + Σ_l V_l(x)·(ρd·⟨N·L⟩ + highlight)·I_l + ρm·I(reflected ray)
// linear and unclamped. Only the terms a material has are evaluated.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/embree_scene.h"
#include "engine/image.h"
#include "engine/scene.h"
#include "engine/shading.h"

namespace cc {

struct RenderOptions {
    int threads = 0;        // 0: every core
    int supersampling = 0;  // 0: the scene's; else N×N rays per pixel
    unsigned terms = kAllTerms;
    std::vector<bool> lights;  // empty: every light; else lights[i] enables light i
    EmbreeOptions embree;
};

struct RenderStats {
    double seconds = 0;  // rendering only, after the scene build
    double build_seconds = 0;
    std::uint64_t primary_rays = 0;
    std::uint64_t shadow_rays = 0;
    std::uint64_t reflection_rays = 0;
    std::uint64_t total_rays() const { return primary_rays + shadow_rays + reflection_rays; }
};

Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

}  // namespace cc
