// Shadow rays from up to 16 points, traced towards one light after another as Embree packets.
// A packet of primary hits sends one shadow packet per light (per sample of an area light), and
// every one of them starts at the same points: what depends on the points alone — the float
// origins, the near end of the tolerance interval, the object each ray leaves — is prepared once
// (EmbreeScene::set_shadow_origins), and each light adds only its directions and far ends
// (EmbreeScene::occluded16). The rays, intervals and answers are those of occluded().
#pragma once

#include <embree3/rtcore.h>

#include <array>

#include "engine/ray.h"

namespace cc {

// Where the rays start: lanes [0, count), the ones with a point.
struct ShadowOrigins {
    int count = 0;
    std::array<bool, 16> present{};  // lane k has a point
    std::array<Vec3, 16> point;
    std::array<double, 16> t_min;  // near end of the interval (shadow_epsilon)
    std::array<int, 16> from;      // the object the ray leaves, or -1 (see occluded())
};

// One light's rays from those origins: lane k traces when `active[k]` (and t_max > t_min).
struct ShadowTargets {
    std::array<bool, 16> active{};
    std::array<Vec3, 16> direction;  // unit length
    std::array<double, 16> t_max;    // far end of the interval
};

// The origins in Embree's form, reused by each light's occluded16 call. Only EmbreeScene reads
// or writes it.
class ShadowPacket {
  public:
    // Every lane an empty ray, so that each lane's data is defined before it first traces: the
    // lanes are set only where the origins have a point (set_shadow_origins), and a lane without
    // one keeps what it held.
    ShadowPacket();

  private:
    friend class EmbreeScene;
    struct Lane {
        unsigned skip_bit = 0;  // the ray-mask bit of the object the ray leaves, or 0
        bool sphere = false;    // that object is a sphere: skipped only when leaving outward
        Vec3 from_center;       // o − c for a sphere
    };
    alignas(64) RTCRay16 rtc_;
    std::array<Ray, 16> rays_;          // double rays the callbacks solve
    std::array<double, 16> t_min_;      // ShadowOrigins::t_min
    std::array<RayInterval, 16> open_;  // open intervals, as closed ones for the solvers
    std::array<Lane, 16> lanes_;
    int count_ = 0;
};

}  // namespace cc
