// A light's arrival at a surface point: what one light delivers there before shadows. The one
// word for "a light's contribution at a point" in the engine; every light kind
// (engine/lights/light.h) yields arrivals, and the direct-lighting module
// (engine/direct_lighting.h) turns each into shading.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "core/vec3.h"
#include "engine/lanes.h"

namespace cc {

struct LightArrival {
    Vec3 to_light;        // unit L, from the point towards the light
    double distance = 0;  // length of the shadow ray; +inf for a directional light
    Rgb intensity;        // I_l times every attenuation factor
};

// A light's arrivals at the points of a packet, lane by lane (engine/lanes.h).
struct ArrivalLanes {
    Vec3Lanes to_light;
    alignas(64) std::array<double, kLanes> distance{};
    alignas(64) std::array<double, kLanes> r{}, g{}, b{};  // the intensity
    std::array<bool, kLanes> reaches{};  // false where the light sends nothing to the lane

    std::optional<LightArrival> at(int k) const {
        if (!reaches[k]) return std::nullopt;
        return LightArrival{to_light.at(k), distance[k], {r[k], g[k], b[k]}};
    }
};

// Where a shadow ray of an arrival aims, and its weight in the light's visibility: a grid area
// light's sub-lights (engine/lights/grid_area.h). A light without them sends one shadow ray along
// its arrival, of weight 1.
struct ShadowSample {
    Vec3 position;
    double weight = 0;
};

}  // namespace cc

namespace cc::lights {

// The engine's light for a kind of the scene's lights (scene.h Light::kind): each kind's file
// specialises it. A kind without one does not compile (engine/lights/light.h).
template <typename SceneKind>
struct EngineLight;

// The knobs (engine/lights/light.h) of a kind without any: no sample count, no seed.
template <typename SceneKind>
struct WithoutKnobs {
    static bool has_sample_count() { return false; }
    static void set_sample_count(SceneKind&, int) {}
    static void offset_seed(SceneKind&, std::uint64_t) {}
};

}  // namespace cc::lights
