#include "engine/visibility.h"

#include "engine/shading.h"  // kFrontSideThreshold

namespace cc {

void PacketVisibility::set_origins(const EmbreeScene& geometry, const Hits& hits, int count,
                                   PacketObserver* observer) {
    origins_.count = count;
    for (int k = 0; k < count; ++k) {
        origins_.present[k] = hits[k].has_value();
        if (!hits[k]) continue;
        origins_.point[k] = hits[k]->point;
        origins_.t_min[k] = shadow_epsilon(hits[k]->point);  // shadow_interval's near end
        origins_.from[k] = hits[k]->object;
    }
    if (observer) observer->shadow_origins(origins_);
    geometry.set_shadow_origins(origins_, packet_);
}

void PacketVisibility::seen(const EmbreeScene& geometry, const Hits& hits,
                            const std::array<Vec3, 16>& normals, int count,
                            const ArrivalLanes& arrival, std::span<const ShadowSample> samples,
                            double* vis, RayCounts& counts, PacketObserver* observer) {
    // Lanes where the light reaches the front side of the hit: only those need a shadow test.
    std::array<bool, 16> lit{};
    for (int k = 0; k < count; ++k) {
        if (!arrival.reaches[k]) continue;
        lit[k] = dot(normals[k], arrival.to_light.at(k)) >= kFrontSideThreshold;
    }
    const std::array<double, 16>& epsilon = origins_.t_min;
    auto run = [&] {
        for (int k = 0; k < count; ++k) counts.shadow += targets_.active[k];
        if (observer) observer->shadow_packet(targets_, count);
        geometry.occluded16(packet_, targets_, blocked_.data());
    };
    if (samples.empty()) {
        for (int k = 0; k < count; ++k) {
            targets_.active[k] = lit[k];
            if (!lit[k]) continue;
            targets_.direction[k] = arrival.to_light.at(k);
            targets_.t_max[k] = shadow_interval_for(epsilon[k], arrival.distance[k]).t_max;
        }
        run();
        for (int k = 0; k < count; ++k) {
            if (targets_.active[k]) vis[k] = blocked_[k] ? 0 : 1;
        }
        return;
    }
    for (int k = 0; k < count; ++k) {
        if (lit[k]) vis[k] = 0;
    }
    for (const ShadowSample& s : samples) {
        for (int k = 0; k < count; ++k) {
            targets_.active[k] = false;
            if (!lit[k]) continue;
            const Vec3 to = s.position - hits[k]->point;
            const double d = length(to);
            if (!(d > 0)) continue;
            targets_.active[k] = true;
            targets_.direction[k] = to / d;
            targets_.t_max[k] = shadow_interval_for(epsilon[k], d).t_max;
        }
        run();
        for (int k = 0; k < count; ++k) {
            if (targets_.active[k] && !blocked_[k]) vis[k] += s.weight;
        }
    }
}

}  // namespace cc
