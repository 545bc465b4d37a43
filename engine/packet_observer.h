// The ray packets render() traces, shown to an observer just before each is traced. The bench's
// bare-Embree figure records them and replays them through Embree alone, so it measures the
// engine's own rays without restating how the engine makes them.
#pragma once

#include "engine/embree_scene.h"
#include "engine/ray.h"

namespace cc {

// Called from the rendering threads, concurrently; one call per packet, in each tile's order.
// Only the packet path is shown: rays traced one at a time (mirror recursion and their shadow
// rays, rect area lights' shadow rays) are not.
class PacketObserver {
  public:
    virtual ~PacketObserver() = default;
    // The arguments of one EmbreeScene::intersect16 call.
    virtual void primary_packet(const Ray* rays, int count, double t_min, double t_max) = 0;
    // The argument of one EmbreeScene::set_shadow_origins call: the shadow packets that follow
    // (up to the next primary packet) start there.
    virtual void shadow_origins(const ShadowOrigins& origins) = 0;
    // The targets of one EmbreeScene::occluded16 call on those origins; lanes [0, count).
    virtual void shadow_packet(const ShadowTargets& targets, int count) = 0;
};

}  // namespace cc
