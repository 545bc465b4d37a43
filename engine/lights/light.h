// The engine's lights: the one interface to read first. One file per kind of the scene's lights
// (scene.h Light::kind) — point.h, spot.h, directional.h, grid_area.h, rect_area.h,
// light_field.h — and environment.h for the scene's environment. Each kind's class is built from
// the scene's light once per render (prepare_light) and yields arrivals (engine/lights/arrival.h):
//
//   kSampled = false (point, spot, directional, grid area): one arrival per point,
//     arrival(p) → optional<LightArrival>     nothing where the light sends nothing to p
//     arrivals(points, lanes)                 the same on a packet's 16 lanes, bit for bit
//     shadow_samples() → span<ShadowSample>   where its shadow rays aim, with their weights;
//                                             empty: one ray along the arrival, of weight 1
//   kSampled = true (rect area, light field): random strata, each an arrival with its own ray,
//     cells()                                 the groups its strata are summed in
//     for_each_arrival(cell, p, path, f)      f(arrival) per stratum of the cell at p, from a key
//                                             of (seed, p, path) (rect_area.h stratum_key)
//
// and carries its knobs, for the harness and the bench (has_sample_count, set_sample_count,
// offset_seed, below). The integrators dispatch on PreparedLight once per light per packet
// (std::visit); a scene kind without its class, or a class without a member a visitor uses, does
// not compile. What an arrival adds to a hit is the direct-lighting module's
// (engine/direct_lighting.h).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <variant>

#include "engine/lights/arrival.h"
#include "engine/lights/directional.h"
#include "engine/lights/grid_area.h"
#include "engine/lights/light_field.h"
#include "engine/lights/point.h"
#include "engine/lights/rect_area.h"
#include "engine/lights/spot.h"
#include "scene/scene.h"

namespace cc {

// One engine light per kind of Light::kind, in its order.
using PreparedLight = std::variant<lights::Point, lights::Spot, lights::Directional,
                                   lights::GridArea, lights::RectArea, lights::LightField>;

// The engine's light for `light` (which must outlive it).
PreparedLight prepare_light(const Light& light);

// The knobs of a scene's light, whatever its kind:
//   has_sample_count: its sample count is an accuracy knob (grid area: n × n sub-lights;
//     rect area: n × n strata; light field: n × n strata per position cell);
//   set_sample_count(n): sets that count (nothing for a light without one);
//   offset_seed(by): adds `by` to the seed of a sampled light's numbers (nothing for the
//     others), so that runs with different offsets are independent estimates.
bool has_sample_count(const Light& light);
void set_sample_count(Light& light, int n);
void offset_seed(Light& light, std::uint64_t by);

// One point at a time, for tests and one-off callers: light's arrival at p (nullopt for the
// sampled lights, whose arrivals are strata), and its arrivals on a packet's lanes (none reach
// for the sampled lights).
std::optional<LightArrival> light_arrival(const Light& light, const Vec3& p);
void light_arrivals(const Light& light, const PointLanes& points, ArrivalLanes& out);

}  // namespace cc
