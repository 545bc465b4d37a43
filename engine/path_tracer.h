// The integrator of scenes with global_illumination (scene.h GlobalIllumination): a path tracer
// with next-event estimation, whose bounce count means what Cycles 3.4's max_bounces means
// (docs/cycles-facts.md §2.2): with B bounces a path has hits x_0 … x_{B+1};
//   - every hit adds its emission (x_0 as the camera sees it, x_k reached by a BSDF direction);
//   - x_0 … x_B add every light by next-event estimation (point, spot, directional and grid area
//     lights with their shadow rays, rect_area lights with their strata, the environment with one
//     importance sample), each as the local model computes it (engine/integrator.h), since each
//     light's value there is Cycles' reflected radiance (docs/blender-mapping.md §1);
//   - x_0 … x_B continue along a cosine-weighted direction ω (density cos θ/π), the throughput
//     multiplied by π·f_r(ω) = shade(ω, 1)/cos θ (ρd for Lambert); a direction that misses sees
//     the environment (weighted against its importance sample by the power heuristic, as in
//     engine/lights/environment.h) or the background.
// No Russian roulette: every path runs to its last bounce (Cycles with min_light_bounces ≥
// max_bounces). Each camera ray traces `samples` paths from its first hit x_0: the lights without
// samples are estimated there once (a function of the point). Path i of the camera ray of
// sub-pixel s is sample s·samples + i of its pixel's Owen-scrambled Sobol sequence
// (engine/sobol.h), and every number of the path is a pair of that sample: at hit x_k, pairs
// k·P + 0 (the environment's importance sample), k·P + 1 (the next direction) and k·P + 2 … (the
// rect_area strata's jitter, one pair per stratum), P = 2 + the strata of all rect_area lights;
// light_field strata keep a hash of (light seed, point, path). Deterministic and independent of
// the threads.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "engine/direct_lighting.h"
#include "engine/embree_scene.h"
#include "engine/lights/environment.h"
#include "engine/lights/light.h"
#include "engine/ray_counts.h"
#include "engine/render_options.h"
#include "engine/sampling.h"
#include "engine/sobol.h"
#include "scene/scene.h"

namespace cc {

class PathTracer {
  public:
    PathTracer(const Scene& scene, const EmbreeScene& geometry, const RenderOptions& options);

    // The mean of `samples` paths from the camera ray of pixel sample `at`.
    Rgb trace_primary(const Ray& ray, const PixelSample& at, RayCounts& counts) const;
    // The same for up to 16 camera rays (a 4×4 block of samples): one rtcIntersect16 packet,
    // and at their first hits, for each path number, the rect_area strata's and the
    // environment's shadow rays as rtcOccluded16 packets (engine/shadow_packet.h), one per
    // stratum; then the 16 paths of that number bounce together (continue_packet). Lane k's
    // value is trace_primary(rays[k], at[k]) up to the order of the sums at x_0.
    void trace_packet(const Ray* rays, const PixelSample* at, int count, Rgb* out,
                      RayCounts& counts) const;

  private:
    // A path's numbers: sample sub·n + i of its pixel's sequence, from pair k·P at hit x_k.
    struct PathNumbers {
        const PixelSequence* sequence;
        std::uint32_t index = 0;
        std::uint32_t first_pair = 0;
        // Where a packet computed them ahead (numbers_ahead): pair first_pair + d is lane
        // `lane` of ahead[d]; else nullptr.
        const SobolLanes* ahead = nullptr;
        int lane = 0;
        Uniform2 pair(std::uint32_t offset) const {
            return ahead ? Uniform2{ahead[offset].x[lane], ahead[offset].y[lane]}
                         : sequence->pair(index, first_pair + offset);
        }
    };
    // Pairs first … first + P − 1 of sample index[k] of *sequences[k] for every lane k with a
    // sequence, 16 lanes at a time (engine/sobol.h scrambled_sobol_lanes): pair first + d of
    // lane k in out[d]'s lane k, the same bits as PathNumbers::pair. Only the pairs the vertex
    // reads: kLightPair with an importance-sampled environment, kBsdfPair where the paths go
    // on (`continues`); a pair left out reads as NaN.
    void numbers_ahead(const std::array<const PixelSequence*, 16>& sequences,
                       const std::array<std::uint32_t, 16>& index, std::uint32_t first,
                       bool continues, std::vector<SobolLanes>& out) const;
    // The environment's importance sample of each lane k with a sequence, from lane k of its
    // pairs kLightPair (numbers_ahead's), drawn together (EnvironmentLight::sample_lanes): out[k].
    void draw_environment_lanes(const std::array<const PixelSequence*, 16>& lanes,
                                const SobolLanes& light_pairs,
                                std::array<std::optional<EnvironmentLight::Sample>, 16>& out) const;
    // The paths of one number i of a packet after x_0, lane by lane: where each stands
    // (continue_path's arguments and its running sum).
    struct PathLanes {
        int count = 0;
        std::array<bool, 16> alive{};
        std::array<Ray, 16> ray;
        std::array<Rgb, 16> throughput;
        std::array<double, 16> bsdf_pdf{};
        std::array<Rgb, 16> radiance;
        std::array<PathNumbers, 16> xi{};
    };
    static constexpr std::uint32_t kLightPair = 0, kBsdfPair = 1, kStrataPair = 2;
    struct Continuation {
        Vec3 direction;
        Rgb weight;  // π·f_r(ω): the throughput's factor
        double pdf;  // cos θ/π
    };
    // Path number `path` after x_0: from the ray leaving x_{k−1} (k ≥ 1) with the throughput so
    // far, its numbers from `key`.
    Rgb continue_path(Ray ray, Rgb throughput, double bsdf_pdf, std::uint64_t path, PathNumbers xi,
                      RayCounts& counts) const;
    // continue_path for every alive lane at once, bounce by bounce: the lanes' rays as one
    // rtcIntersect16 packet, their hits' rect_area strata and environment samples as
    // rtcOccluded16 packets by term (the j-th shadowed term of every lane in packet j), each
    // lane's sums then taken in continue_path's order, so lanes.radiance[k] is continue_path's
    // value to the bit, with the same rays counted.
    void continue_packet(PathLanes& lanes, std::uint64_t path, RayCounts& counts) const;
    // The next-event estimate at a hit of the lights without samples: point, spot, directional
    // and grid area lights (a function of the point).
    Rgb direct_unsampled(const Material& m, const SurfaceHit& hit, const Vec3& N, const Vec3& D,
                         RayCounts& counts) const;
    // The sampled lights' strata at a hit: rect_area strata jittered by the path's pairs,
    // light_field strata by a hash of (seed, point, path).
    // Without `rect_area`, the light_field strata alone.
    Rgb direct_sampled(const Material& m, const SurfaceHit& hit, const Vec3& N, const Vec3& D,
                       std::uint64_t path, const PathNumbers& xi, RayCounts& counts,
                       bool rect_area = true) const;
    // The sampled lights' arrivals at a hit, in the lights' order: rect(light, a) for each
    // rect_area stratum jittered by its pair of the path's sequence (skipped without
    // `rect_area`), sampled(light, a) for each light_field stratum (none for sampled = nullptr).
    template <typename Rect, typename Sampled>
    void for_each_sampled_arrival(const SurfaceHit& hit, std::uint64_t path, const PathNumbers& xi,
                                  bool rect_area, Rect&& rect, Sampled&& sampled) const;
    // One importance sample of the environment from ξ, MIS-weighted; 0 without one.
    Rgb environment_sample(const Material& m, const SurfaceHit& hit, const Vec3& N, const Vec3& D,
                           const Uniform2& xi, RayCounts& counts) const;
    // Whether the scene has an environment drawn by its importance map
    // (engine/lights/environment.h).
    bool importance_sampled() const {
        return environment_ &&
               environment_->environment().sampling == EnvironmentSampling::kImportance;
    }
    // What a path direction that hits nothing sees, reached with BSDF density bsdf_pdf.
    Rgb missed(const Vec3& direction, double bsdf_pdf) const;
    // The cosine-weighted continuation from ξ; none below the surface or with zero weight.
    std::optional<Continuation> scatter(const Material& m, const Vec3& N, const Vec3& D,
                                        const Uniform2& xi) const;
    const Scene& scene_;
    const EmbreeScene& geometry_;
    unsigned terms_;
    DirectLighting lighting_;
    GlobalIllumination gi_;
    std::vector<ActiveLight> lights_;
    std::optional<EnvironmentLight> environment_;
    Rgb background_;
    // Whether x_{B+1} can add anything (an emitter, the environment or a background): without
    // one, the paths end at x_B, whose continuation would only find zero.
    bool last_hit_adds_ = false;
    std::uint32_t pairs_per_vertex_ = kStrataPair;  // P: the pairs a hit takes
};

}  // namespace cc
