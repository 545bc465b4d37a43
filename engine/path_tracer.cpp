#include "engine/path_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/sampling.h"
#include "engine/shading.h"
#include "engine/sobol.h"
#include "engine/visibility.h"

namespace cc {

PathTracer::PathTracer(const Scene& scene, const EmbreeScene& geometry,
                       const RenderOptions& options)
    : scene_(scene),
      geometry_(geometry),
      terms_(options.terms),
      lighting_(options.terms, options.fault),
      gi_(*scene.global_illumination) {
    lights_ = active_lights(scene, options.lights);
    if (scene.environment) environment_.emplace(*scene.environment);
    if (terms_ & kTermBackground) background_ = scene.background.value_or(Rgb{});
    const bool emitters = std::any_of(scene.materials.begin(), scene.materials.end(),
                                      [](const Material& m) { return m.emission.has_value(); });
    last_hit_adds_ =
        emitters || environment_ || background_.r > 0 || background_.g > 0 || background_.b > 0;
    for (const ActiveLight& active : lights_) {
        if (const auto* rect = std::get_if<lights::RectArea>(&active.source))
            pairs_per_vertex_ += static_cast<std::uint32_t>(rect->strata());
    }
}

Rgb PathTracer::direct_unsampled(const Material& m, const SurfaceHit& hit, const Vec3& N,
                                 const Vec3& D, RayCounts& counts) const {
    Rgb sum;
    for (const ActiveLight& active : lights_) {
        std::visit(
            [&](const auto& source) {
                if constexpr (!std::decay_t<decltype(source)>::kSampled) {
                    const std::optional<LightArrival> a = source.arrival(hit.point);
                    if (!a) return;
                    sum += lighting_.arrival_light(
                        m, *active.light, N, D, *a, [&](const LightArrival& arrival) {
                            return RayVisibility::seen(geometry_, hit, arrival,
                                                       source.shadow_samples(), counts);
                        });
                }
            },
            active.source);
    }
    return sum;
}

template <typename Rect, typename Sampled>
void PathTracer::for_each_sampled_arrival(const SurfaceHit& hit, std::uint64_t path,
                                          const PathNumbers& xi, bool rect_area, Rect&& rect,
                                          Sampled&& sampled) const {
    std::uint32_t pair = kStrataPair;  // from xi.first_pair
    for (const ActiveLight& active : lights_) {
        std::visit(
            [&](const auto& source) {
                using Source = std::decay_t<decltype(source)>;
                if constexpr (std::is_same_v<Source, lights::RectArea>) {
                    if (!rect_area) return;
                    // Stratum (i, j) jittered by its own pair of the path's sequence.
                    const int n = source.grid();
                    source.for_each_jittered_arrival(
                        hit.point,
                        [&](int i, int j) {
                            return xi.pair(pair + static_cast<std::uint32_t>(j * n + i));
                        },
                        [&](const LightArrival& a) { rect(active, a); });
                    pair += static_cast<std::uint32_t>(source.strata());
                } else if constexpr (Source::kSampled &&
                                     !std::is_same_v<std::decay_t<Sampled>, std::nullptr_t>) {
                    for (int c = 0; c < source.cells(); ++c) {
                        // A generic lambda, so that its body is instantiated only where this
                        // branch is kept (clang checks a plain lambda's body in a discarded one).
                        source.for_each_arrival(c, hit.point, path,
                                                [&](const auto& a) { sampled(active, a); });
                    }
                }
            },
            active.source);
    }
}

Rgb PathTracer::direct_sampled(const Material& m, const SurfaceHit& hit, const Vec3& N,
                               const Vec3& D, std::uint64_t path, const PathNumbers& xi,
                               RayCounts& counts, bool rect_area) const {
    // Each stratum is a point light with its own shadow ray, added to sum.
    Rgb sum;
    const auto add = [&](const ActiveLight& active, const LightArrival& a) {
        sum += lighting_.arrival_light(m, *active.light, N, D, a, [&](const LightArrival& stratum) {
            return RayVisibility::seen(geometry_, hit, stratum, {}, counts);
        });
    };
    for_each_sampled_arrival(hit, path, xi, rect_area, add, add);
    return sum;
}

Rgb PathTracer::environment_sample(const Material& m, const SurfaceHit& hit, const Vec3& N,
                                   const Vec3& D, const Uniform2& xi, RayCounts& counts) const {
    if (!importance_sampled()) return {};
    // One importance sample of the map, weighted against the BSDF direction (whose miss adds the
    // other half of the power heuristic in continue_path()).
    const auto s = environment_->sample(xi.x1, xi.x2);
    if (!s) return {};
    const double weight = power_weight_over_pdf(s->pdf, dot(N, s->direction) / std::numbers::pi);
    return lighting_.environment_arrival(
        m, N, D, {s->direction, INFINITY, s->radiance * (1 / std::numbers::pi)},
        [&](const LightArrival& a) {
            return shadow_ray_blocked(geometry_, hit, a.to_light, INFINITY, counts) ? 0.0 : weight;
        });
}

Rgb PathTracer::missed(const Vec3& direction, double bsdf_pdf) const {
    if (!environment_) return background_;
    if (environment_->environment().sampling != EnvironmentSampling::kImportance)
        return environment_->radiance(direction);
    const EnvironmentLight::Lookup at = environment_->lookup(direction);
    return at.radiance * (power_weight_over_pdf(bsdf_pdf, at.pdf) * bsdf_pdf);
}

std::optional<PathTracer::Continuation> PathTracer::scatter(const Material& m, const Vec3& N,
                                                            const Vec3& D,
                                                            const Uniform2& xi) const {
    const Vec3 w = cosine_direction(N, xi.x1, xi.x2);
    const double cos = dot(N, w);
    if (!(cos >= kFrontSideThreshold)) return std::nullopt;
    const Rgb weight = direct_light(m, N, D, w, {1, 1, 1}, terms_) * (1 / cos);
    if (!(weight.r > 0 || weight.g > 0 || weight.b > 0)) return std::nullopt;
    return Continuation{w, weight, cos / std::numbers::pi};
}

void PathTracer::numbers_ahead(const std::array<const PixelSequence*, 16>& sequences,
                               const std::array<std::uint32_t, 16>& index, std::uint32_t first,
                               bool continues, std::vector<SobolLanes>& out) const {
    const std::uint32_t P = pairs_per_vertex_;
    if (out.size() < P) out.resize(P);  // every lane read is written below, the others finite
    const bool importance = importance_sampled();
    for (std::uint32_t d = 0; d < P; ++d) {
        SobolLanes& lanes = out[d];
        if ((d == kLightPair && !importance) || (d == kBsdfPair && !continues)) {
            std::fill(std::begin(lanes.x), std::end(lanes.x), std::nan(""));
            std::fill(std::begin(lanes.y), std::end(lanes.y), std::nan(""));
            continue;
        }
        for (int k = 0; k < 16; ++k) {
            if (sequences[k]) sequences[k]->set_lane(lanes, k, index[k], first + d);
        }
        scrambled_sobol_lanes(lanes);
    }
}

void PathTracer::draw_environment_lanes(
    const std::array<const PixelSequence*, 16>& lanes, const SobolLanes& light_pairs,
    std::array<std::optional<EnvironmentLight::Sample>, 16>& out) const {
    std::array<double, 16> xi1, xi2;
    std::array<int, 16> lane_of;
    int count = 0;
    for (int k = 0; k < 16; ++k) {
        if (!lanes[k]) continue;
        xi1[count] = light_pairs.x[k];
        xi2[count] = light_pairs.y[k];
        lane_of[count++] = k;
    }
    std::array<std::optional<EnvironmentLight::Sample>, 16> drawn;
    environment_->sample_lanes(xi1.data(), xi2.data(), count, drawn.data());
    for (int j = 0; j < count; ++j) out[lane_of[j]] = drawn[j];
}

Rgb PathTracer::continue_path(Ray ray, Rgb throughput, double bsdf_pdf, std::uint64_t path,
                              PathNumbers xi, RayCounts& counts) const {
    Rgb radiance;
    for (int k = 1; k <= gi_.bounces + 1; ++k) {
        const auto hit = geometry_.intersect(ray, kMinHitDistance, kMaxDistance);
        if (!hit) return radiance + throughput * missed(ray.direction, bsdf_pdf);
        const Vec3 D = ray.direction;
        const Vec3 N = dot(hit->normal, D) > 0 ? -hit->normal : hit->normal;
        const Material& m = scene_.materials[scene_.objects[hit->object].material];
        if (m.emission) radiance += throughput * *m.emission;
        if (k == gi_.bounces + 1) break;
        xi.first_pair = static_cast<std::uint32_t>(k) * pairs_per_vertex_;
        const Rgb direct = direct_unsampled(m, *hit, N, D, counts) +
                           direct_sampled(m, *hit, N, D, path, xi, counts) +
                           environment_sample(m, *hit, N, D, xi.pair(kLightPair), counts);
        radiance += throughput * direct;
        if (k == gi_.bounces && !last_hit_adds_) break;
        const auto next = scatter(m, N, D, xi.pair(kBsdfPair));
        if (!next) break;
        throughput = throughput * next->weight;
        bsdf_pdf = next->pdf;
        ray = {hit->point, next->direction};
        ++counts.reflection;
    }
    return radiance;
}

namespace {

// One lane's next-event term at a hit of continue_packet, in continue_path's order of sums: its
// value with the light seen, and its shadow ray (an index among the lane's), or -1 for a term
// that asked for none or was seen already.
struct BounceTerm {
    Rgb value;
    int ray = -1;
};
struct BounceShadowRay {
    Vec3 direction;
    double distance = 0;
    bool blocked = false;
};
// Per thread, reused from bounce to bounce: a lane's terms and shadow rays at its hit.
struct BounceLanes {
    std::array<std::vector<BounceTerm>, 16> terms;
    std::array<std::vector<BounceShadowRay>, 16> rays;
};
thread_local BounceLanes path_bounce_lanes;
// Per thread, the packet's numbers computed ahead (PathTracer::numbers_ahead): at x_0, and at
// the hits of the bounce continue_packet traces.
thread_local std::vector<SobolLanes> first_hit_numbers, bounce_numbers;

}  // namespace

void PathTracer::continue_packet(PathLanes& lanes, std::uint64_t path, RayCounts& counts) const {
    BounceLanes& scratch = path_bounce_lanes;
    std::array<Ray, 16> rays;
    std::array<int, 16> lane_of{};
    std::array<RayInterval, 16> ranges;
    ranges.fill({kMinHitDistance, kMaxDistance});
    std::array<std::optional<SurfaceHit>, 16> hits;
    std::array<Vec3, 16> normals;
    std::array<const Material*, 16> materials{};
    std::array<Rgb, 16> unsampled;
    std::array<BounceTerm, 16> environment;
    ShadowOrigins origins;
    ShadowPacket packet;
    ShadowTargets targets;
    std::array<bool, 16> blocked{};
    const bool importance = importance_sampled();
    std::array<std::optional<EnvironmentLight::Sample>, 16> environment_samples;
    for (int b = 1; b <= gi_.bounces + 1; ++b) {
        // The alive lanes, packed: slot j is lane lane_of[j].
        int count = 0;
        for (int k = 0; k < lanes.count; ++k) {
            if (!lanes.alive[k]) continue;
            lane_of[count] = k;
            rays[count++] = lanes.ray[k];
        }
        if (count == 0) return;
        geometry_.intersect16(rays.data(), count, ranges.data(), hits.data(), false);
        // The numbers of the hits that go on: slot j's in lane j of bounce_numbers.
        std::array<const PixelSequence*, 16> sequences{};
        std::array<std::uint32_t, 16> index{};
        if (b < gi_.bounces + 1) {
            for (int j = 0; j < count; ++j) {
                if (!hits[j]) continue;
                sequences[j] = lanes.xi[lane_of[j]].sequence;
                index[j] = lanes.xi[lane_of[j]].index;
            }
            numbers_ahead(sequences, index, static_cast<std::uint32_t>(b) * pairs_per_vertex_,
                          b < gi_.bounces || last_hit_adds_, bounce_numbers);
            if (importance) {
                draw_environment_lanes(sequences, bounce_numbers[kLightPair], environment_samples);
            }
        }
        origins.count = count;
        std::size_t deepest = 0;
        for (int j = 0; j < count; ++j) {
            const int k = lane_of[j];
            origins.present[j] = false;
            if (!hits[j]) {
                lanes.radiance[k] +=
                    lanes.throughput[k] * missed(rays[j].direction, lanes.bsdf_pdf[k]);
                lanes.alive[k] = false;
                continue;
            }
            const SurfaceHit& hit = *hits[j];
            const Vec3& D = rays[j].direction;
            const Vec3 N = dot(hit.normal, D) > 0 ? -hit.normal : hit.normal;
            const Material& m = scene_.materials[scene_.objects[hit.object].material];
            if (m.emission) lanes.radiance[k] += lanes.throughput[k] * *m.emission;
            if (b == gi_.bounces + 1) {
                lanes.alive[k] = false;
                continue;
            }
            normals[j] = N;
            materials[j] = &m;
            PathNumbers& xi = lanes.xi[k];
            xi.first_pair = static_cast<std::uint32_t>(b) * pairs_per_vertex_;
            xi.ahead = bounce_numbers.data();
            xi.lane = j;
            unsampled[j] = direct_unsampled(m, hit, N, D, counts);
            std::vector<BounceTerm>& terms = scratch.terms[j];
            std::vector<BounceShadowRay>& shadow = scratch.rays[j];
            terms.clear();
            shadow.clear();
            // The term's value with the light seen, and its ray where it asks for one.
            const auto deferred = [&](const Vec3& direction, double distance, double seen) {
                return [&shadow, direction, distance, seen](const LightArrival&) {
                    shadow.push_back({direction, distance});
                    return seen;
                };
            };
            for_each_sampled_arrival(
                hit, path, xi, true,
                [&](const ActiveLight& active, const LightArrival& a) {
                    const std::size_t before = shadow.size();
                    const Rgb value = lighting_.arrival_light(
                        m, *active.light, N, D, a, deferred(a.to_light, a.distance, 1.0));
                    terms.push_back(
                        {value, shadow.size() > before ? static_cast<int>(before) : -1});
                },
                [&](const ActiveLight& active, const LightArrival& a) {
                    terms.push_back({lighting_.arrival_light(m, *active.light, N, D, a,
                                                             [&](const LightArrival& stratum) {
                                                                 return RayVisibility::seen(
                                                                     geometry_, hit, stratum, {},
                                                                     counts);
                                                             }),
                                     -1});
                });
            environment[j] = {};
            if (importance) {
                if (const auto& s = environment_samples[j]) {
                    // As environment_sample().
                    const double weight =
                        power_weight_over_pdf(s->pdf, dot(N, s->direction) / std::numbers::pi);
                    const std::size_t before = shadow.size();
                    environment[j].value = lighting_.environment_arrival(
                        m, N, D, {s->direction, INFINITY, s->radiance * (1 / std::numbers::pi)},
                        deferred(s->direction, INFINITY, weight));
                    if (shadow.size() > before) environment[j].ray = static_cast<int>(before);
                }
            }
            origins.present[j] = true;
            origins.point[j] = hit.point;
            origins.t_min[j] = shadow_epsilon(hit.point);
            origins.from[j] = hit.object;
            deepest = std::max(deepest, shadow.size());
        }
        if (deepest > 0) {
            geometry_.set_shadow_origins(origins, packet);
            for (std::size_t r = 0; r < deepest; ++r) {
                for (int j = 0; j < count; ++j) {
                    targets.active[j] = origins.present[j] && r < scratch.rays[j].size();
                    if (!targets.active[j]) continue;
                    const BounceShadowRay& ray = scratch.rays[j][r];
                    targets.direction[j] = ray.direction;
                    targets.t_max[j] = shadow_interval_for(origins.t_min[j], ray.distance).t_max;
                    ++counts.shadow;
                }
                geometry_.occluded16(packet, targets, blocked.data());
                for (int j = 0; j < count; ++j) {
                    if (targets.active[j]) scratch.rays[j][r].blocked = blocked[j];
                }
            }
        }
        for (int j = 0; j < count; ++j) {
            if (!origins.present[j]) continue;
            const int k = lane_of[j];
            const std::vector<BounceShadowRay>& shadow = scratch.rays[j];
            const auto seen = [&](const BounceTerm& term) {
                return term.ray < 0 || !shadow[static_cast<std::size_t>(term.ray)].blocked
                           ? term.value
                           : Rgb{};
            };
            // continue_path's direct_unsampled + direct_sampled + environment_sample.
            Rgb sampled;
            for (const BounceTerm& term : scratch.terms[j]) sampled += seen(term);
            const Rgb direct = unsampled[j] + sampled + seen(environment[j]);
            lanes.radiance[k] += lanes.throughput[k] * direct;
            if (b == gi_.bounces && !last_hit_adds_) {
                lanes.alive[k] = false;
                continue;
            }
            const auto next =
                scatter(*materials[j], normals[j], rays[j].direction, lanes.xi[k].pair(kBsdfPair));
            if (!next) {
                lanes.alive[k] = false;
                continue;
            }
            lanes.throughput[k] = lanes.throughput[k] * next->weight;
            lanes.bsdf_pdf[k] = next->pdf;
            lanes.ray[k] = {hits[j]->point, next->direction};
            ++counts.reflection;
        }
    }
}

Rgb PathTracer::trace_primary(const Ray& ray, const PixelSample& at, RayCounts& counts) const {
    const auto hit = geometry_.intersect(ray, kMinHitDistance, kMaxDistance);
    if (!hit) {
        const bool sees_map = environment_ && environment_->environment().visible_to_camera &&
                              (terms_ & kTermBackground);
        return sees_map ? environment_->radiance(ray.direction) : background_;
    }
    const Vec3 D = ray.direction;
    const Vec3 N = dot(hit->normal, D) > 0 ? -hit->normal : hit->normal;
    const Material& m = scene_.materials[scene_.objects[hit->object].material];
    Rgb radiance = m.emission ? *m.emission : Rgb{};
    // x_0 is the same hit for every path of this ray: the lights without samples (a function of
    // the point) are estimated once; path i is sample sub·n + i of the pixel's sequence
    // (engine/sobol.h), whose pairs at each hit jitter the rect_area strata, draw the
    // environment's light sample and the next direction.
    radiance += direct_unsampled(m, *hit, N, D, counts);
    const auto n = static_cast<std::uint32_t>(gi_.samples);
    const PixelSequence sequence = pixel_sequence(gi_.seed, at);
    PathNumbers xi{&sequence, 0, 0};
    Rgb paths;
    for (std::uint32_t i = 0; i < n; ++i) {
        xi.index = at.sub * n + i;
        xi.first_pair = 0;
        paths += direct_sampled(m, *hit, N, D, i, xi, counts) +
                 environment_sample(m, *hit, N, D, xi.pair(kLightPair), counts);
        if (gi_.bounces == 0 && !last_hit_adds_) continue;
        const auto next = scatter(m, N, D, xi.pair(kBsdfPair));
        if (!next) continue;
        ++counts.reflection;
        paths +=
            continue_path({hit->point, next->direction}, next->weight, next->pdf, i, xi, counts);
    }
    return radiance + paths * (1.0 / n);
}

void PathTracer::trace_packet(const Ray* rays, const PixelSample* at, int count, Rgb* out,
                              RayCounts& counts) const {
    std::array<std::optional<SurfaceHit>, 16> hits;
    geometry_.intersect16(rays, count, kMinHitDistance, kMaxDistance, hits.data());
    std::array<Vec3, 16> normals;
    std::array<const Material*, 16> materials{};
    ShadowOrigins origins;
    origins.count = count;
    for (int k = 0; k < count; ++k) {
        origins.present[k] = hits[k].has_value();
        if (!hits[k]) {
            const bool sees_map = environment_ && environment_->environment().visible_to_camera &&
                                  (terms_ & kTermBackground);
            out[k] = sees_map ? environment_->radiance(rays[k].direction) : background_;
            continue;
        }
        const SurfaceHit& hit = *hits[k];
        const Vec3& D = rays[k].direction;
        normals[k] = dot(hit.normal, D) > 0 ? -hit.normal : hit.normal;
        materials[k] = &scene_.materials[scene_.objects[hit.object].material];
        out[k] = materials[k]->emission ? *materials[k]->emission : Rgb{};
        out[k] += direct_unsampled(*materials[k], hit, normals[k], D, counts);
        origins.point[k] = hit.point;
        origins.t_min[k] = shadow_epsilon(hit.point);
        origins.from[k] = hit.object;
    }
    ShadowPacket packet;
    geometry_.set_shadow_origins(origins, packet);
    // Per lane, the shadowed terms of one path at x_0, in order: each rect_area stratum that
    // asks for a ray, then the environment's sample. Term j of every lane goes in packet j.
    struct ShadowedTerm {
        Rgb value;  // with visibility 1
        Vec3 direction;
        double distance = 0;
    };
    const std::size_t most = pairs_per_vertex_ - kStrataPair + 1;
    // Per thread, kept from packet to packet (every entry read is written first).
    static thread_local std::vector<ShadowedTerm> terms;
    terms.resize(16 * most);
    std::array<std::size_t, 16> term_count{};
    std::array<Rgb, 16> paths;
    // Each lane's sequence, built once (a default-constructed one would hash its seeds too).
    std::array<std::optional<PixelSequence>, 16> sequences;
    for (int k = 0; k < count; ++k) sequences[k].emplace(pixel_sequence(gi_.seed, at[k]));
    ShadowTargets targets;
    std::array<bool, 16> blocked{};
    PathLanes lanes;
    std::array<bool, 16> started{};
    const auto n = static_cast<std::uint32_t>(gi_.samples);
    const bool importance = importance_sampled();
    std::array<std::optional<EnvironmentLight::Sample>, 16> environment_samples;
    std::array<const PixelSequence*, 16> lane_sequences{};
    for (int k = 0; k < count; ++k) {
        if (hits[k]) lane_sequences[k] = &*sequences[k];
    }
    std::array<std::uint32_t, 16> index{};
    for (std::uint32_t i = 0; i < n; ++i) {
        for (int k = 0; k < count; ++k) index[k] = at[k].sub * n + i;
        numbers_ahead(lane_sequences, index, 0, gi_.bounces > 0 || last_hit_adds_,
                      first_hit_numbers);
        const auto numbers = [&](int k) {
            return PathNumbers{&*sequences[k], index[k], 0, first_hit_numbers.data(), k};
        };
        if (importance) {
            draw_environment_lanes(lane_sequences, first_hit_numbers[kLightPair],
                                   environment_samples);
        }
        std::size_t deepest = 0;
        for (int k = 0; k < count; ++k) {
            term_count[k] = 0;
            if (!hits[k]) continue;
            const SurfaceHit& hit = *hits[k];
            const Material& m = *materials[k];
            const Vec3& N = normals[k];
            const Vec3& D = rays[k].direction;
            const PathNumbers xi = numbers(k);
            ShadowedTerm* lane = terms.data() + static_cast<std::size_t>(k) * most;
            std::size_t& t = term_count[k];
            // What arrival_light() adds with the stratum seen, and whether it asked.
            for_each_sampled_arrival(
                hit, i, xi, true,
                [&](const ActiveLight& active, const LightArrival& arrival) {
                    bool asked = false;
                    const Rgb value = lighting_.arrival_light(m, *active.light, N, D, arrival,
                                                              [&](const LightArrival&) {
                                                                  asked = true;
                                                                  return 1.0;
                                                              });
                    if (!asked) {
                        paths[k] += value;
                    } else if (value.r != 0 || value.g != 0 || value.b != 0) {
                        lane[t++] = {value, arrival.to_light, arrival.distance};
                    }
                },
                nullptr);
            paths[k] += direct_sampled(m, hit, N, D, i, xi, counts, false);
            if (importance) {
                if (const auto& s = environment_samples[k]) {
                    // As environment_sample(), the shadow ray's answer taken after the packet.
                    const double weight =
                        power_weight_over_pdf(s->pdf, dot(N, s->direction) / std::numbers::pi);
                    bool asked = false;
                    const Rgb value = lighting_.environment_arrival(
                        m, N, D, {s->direction, INFINITY, s->radiance * (1 / std::numbers::pi)},
                        [&](const LightArrival&) {
                            asked = true;
                            return weight;
                        });
                    if (!asked) {
                        paths[k] += value;
                    } else if (value.r != 0 || value.g != 0 || value.b != 0) {
                        lane[t++] = {value, s->direction, INFINITY};
                    }
                }
            }
            deepest = std::max(deepest, t);
        }
        for (std::size_t j = 0; j < deepest; ++j) {
            for (int k = 0; k < count; ++k) {
                targets.active[k] = j < term_count[k];
                if (!targets.active[k]) continue;
                const ShadowedTerm& term = terms[static_cast<std::size_t>(k) * most + j];
                targets.direction[k] = term.direction;
                targets.t_max[k] = shadow_interval_for(origins.t_min[k], term.distance).t_max;
                ++counts.shadow;
            }
            geometry_.occluded16(packet, targets, blocked.data());
            for (int k = 0; k < count; ++k) {
                if (targets.active[k] && !blocked[k])
                    paths[k] += terms[static_cast<std::size_t>(k) * most + j].value;
            }
        }
        if (gi_.bounces == 0 && !last_hit_adds_) continue;
        lanes.count = count;
        for (int k = 0; k < count; ++k) {
            lanes.alive[k] = false;
            if (!hits[k]) continue;
            const PathNumbers xi = numbers(k);
            const auto next =
                scatter(*materials[k], normals[k], rays[k].direction, xi.pair(kBsdfPair));
            if (!next) continue;
            ++counts.reflection;
            lanes.alive[k] = true;
            lanes.ray[k] = {hits[k]->point, next->direction};
            lanes.throughput[k] = next->weight;
            lanes.bsdf_pdf[k] = next->pdf;
            lanes.radiance[k] = {};
            lanes.xi[k] = xi;
        }
        started = lanes.alive;
        continue_packet(lanes, i, counts);
        for (int k = 0; k < count; ++k) {
            if (started[k]) paths[k] += lanes.radiance[k];
        }
    }
    for (int k = 0; k < count; ++k) {
        if (hits[k]) out[k] += paths[k] * (1.0 / n);
    }
}

}  // namespace cc
