// Whitted-style local illumination (the lecture's model, with POV-Ray's rules where it has one):
//   I = ρa·Ia + Σ_l V_l(x)·(ρd·⟨N·L⟩ + highlight)·I_l + ρm·I(reflected ray)
// linear and unclamped. Only the terms a material has are evaluated.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/embree_scene.h"
#include "engine/fault_injection.h"
#include "engine/packet_observer.h"
#include "engine/shading.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

// render() works in tiles of kRenderTile × kRenderTile pixels on a fixed grid from the top-left
// corner; a band of rows (RenderOptions::rows) is whole rows of tiles.
inline constexpr int kRenderTile = 16;

// Pixel rows [begin, end) of the image.
struct RowBand {
    int begin = 0, end = 0;
};

struct RenderOptions {
    int threads = 0;        // 0: every core
    int supersampling = 0;  // 0: the scene's; else N×N rays per pixel
    unsigned terms = kAllTerms;
    std::vector<bool> lights;  // empty: every light; else lights[i] enables light i
    EmbreeOptions embree;
    FaultInjection fault;
    // For the bench: render only these rows, in the same 16×16 tiles as the whole image (the
    // rest of the returned image is left unset); show each ray packet to `observer`.
    std::optional<RowBand> rows;
    PacketObserver* observer = nullptr;
};

struct RenderStats {
    double seconds = 0;  // rendering only, after the scene build
    double build_seconds = 0;
    std::uint64_t primary_rays = 0;
    std::uint64_t shadow_rays = 0;
    std::uint64_t reflection_rays = 0;
    std::uint64_t transmitted_rays = 0;  // transparency only (engine/transparency.h)
    std::uint64_t total_rays() const {
        return primary_rays + shadow_rays + reflection_rays + transmitted_rays;
    }
};

Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The most POV-Ray's last-occluder cache can take from each pixel of render()'s image
// (engine/shadow_ambiguity.h): for every shadow sample j of light l the cache may block,
//   w_j·(ρd·⟨N·L⟩ + highlight)·I_l
// (w_j = 1 for a single-ray light, the hierarchical weight for a grid area light), carried
// through mirror reflections by ρm and averaged over the pixel's samples as render() averages.
// The visibility is linear in the samples' verdicts (full subdivision, lights.h), so POV-Ray's
// pixel lies within [I − bound, I] up to float rounding. Zero where nothing can be blocked, for
// sampled rect area lights (never a POV-Ray reference), and for scenes with transparency, whose
// integrator does not compute it: none of their pixels can be explained by it.
Image shadow_cache_bound(const Scene& scene, const RenderOptions& options = {});

}  // namespace cc
