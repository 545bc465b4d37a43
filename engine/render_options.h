// What a render is asked for (RenderOptions) and what it reports (RenderStats), for every
// integrator (engine/integrator.h dispatches to them).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/embree_scene.h"
#include "engine/fault_injection.h"
#include "engine/packet_observer.h"
#include "engine/shading.h"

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

}  // namespace cc
