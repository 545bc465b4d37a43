#include "engine/lights/light.h"

#include <type_traits>

namespace cc {
namespace {

// The engine class of a scene kind (lights::EngineLight, specialised in each kind's file).
template <typename SceneKind>
using EngineLightOf = typename lights::EngineLight<std::decay_t<SceneKind>>::type;

}  // namespace

PreparedLight prepare_light(const Light& light) {
    return std::visit(
        [&](const auto& kind) -> PreparedLight {
            return EngineLightOf<decltype(kind)>(light, kind);
        },
        light.kind);
}

bool has_sample_count(const Light& light) {
    return std::visit(
        [](const auto& kind) { return EngineLightOf<decltype(kind)>::has_sample_count(); },
        light.kind);
}

void set_sample_count(Light& light, int n) {
    std::visit([n](auto& kind) { EngineLightOf<decltype(kind)>::set_sample_count(kind, n); },
               light.kind);
}

void offset_seed(Light& light, std::uint64_t by) {
    std::visit([by](auto& kind) { EngineLightOf<decltype(kind)>::offset_seed(kind, by); },
               light.kind);
}

std::optional<LightArrival> light_arrival(const Light& light, const Vec3& p) {
    return std::visit(
        [&](const auto& source) -> std::optional<LightArrival> {
            if constexpr (std::decay_t<decltype(source)>::kSampled) {
                return std::nullopt;
            } else {
                return source.arrival(p);
            }
        },
        prepare_light(light));
}

void light_arrivals(const Light& light, const PointLanes& points, ArrivalLanes& out) {
    std::visit(
        [&](const auto& source) {
            if constexpr (std::decay_t<decltype(source)>::kSampled) {
                out.reaches.fill(false);
            } else {
                source.arrivals(points, out);
            }
        },
        prepare_light(light));
}

}  // namespace cc
