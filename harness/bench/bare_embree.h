// The bench's "engine vs bare Embree" figure: the engine's own ray packets, recorded as it
// renders (engine/packet_observer.h), replayed through Embree alone and timed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/bench/measure.h"
#include "scene/scene.h"

namespace cc {

struct BareEmbree {
    // Median over the runs of the replays, summed over the bands: the time spent tracing,
    // summed over the threads and divided by their number.
    double seconds = 0;
    // The engine rendering the same bands (RenderStats::seconds, no BVH build), timed in turn
    // with the replays: in each run, each band is rendered and then replayed, back to back.
    double engine_seconds = 0;  // median over the runs, summed over the bands
    // The engine's share of the bare-Embree throughput on these rays, bare / engine time: the
    // median over the runs of each run's ratio, and its range.
    Timing share;
    std::uint64_t primary = 0;  // rays replayed, counted as RenderStats counts them
    std::uint64_t shadow = 0;
    std::vector<std::string> left_out;  // rays the engine traces that the bare figure does not
};

// The scene is rendered band by band (bounded memory), untimed, recording every packet; each
// band's packets are then traced `runs` times with rtcIntersect16 (no refinement) and
// rtcOccluded16 alone, on `threads` threads, each replay just after a timed render of the same
// band. Pairing render and replay so, rather than timing whole frames and whole replays apart,
// keeps bursts of load on a shared machine out of the ratio. Only the tracing is timed: each
// chunk of recorded packets is read into the L1 cache first, as the engine's own rays are there
// when it traces them.
BareEmbree bare_embree(const Scene& scene, int threads, int runs);

}  // namespace cc
