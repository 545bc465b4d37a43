// The bench's "engine vs bare Embree" figure: the engine's own ray packets, recorded as it
// renders (engine/packet_observer.h), replayed through Embree alone and timed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/scene.h"

namespace cc {

struct BareEmbree {
    double seconds = 0;         // median over the runs of the replays, summed over the bands
    std::uint64_t primary = 0;  // rays replayed, counted as RenderStats counts them
    std::uint64_t shadow = 0;
    std::vector<std::string> left_out;  // rays the engine traces that the bare figure does not
};

// The scene is rendered band by band (bounded memory), untimed, recording every packet; each
// band's packets are then traced `runs` times with rtcIntersect16 (no refinement) and
// rtcOccluded16 alone, on `threads` threads, a tile's worth of packets per task.
BareEmbree bare_embree(const Scene& scene, int threads, int runs);

}  // namespace cc
