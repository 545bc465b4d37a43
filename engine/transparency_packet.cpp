// WhittedTracer's packets (engine/transparency.h): the recursion of transparency.cpp traced level
// by level. Every ray of a packet's trees is a node; the nodes of one level are traced together,
// then shaded, and their children form the next level. A node keeps what its colour needs from
// its children (filCol, fade, the reflectance), and the colours are summed from the last node to
// the first, so each is C = local + transmitted + reflected in the recursion's order. Shadow rays
// are chains: a segment to the next surface, restarted beyond each transparent one, every
// chain's next segment traced together with the others'.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/lanes.h"
#include "engine/shading.h"
#include "engine/transparency.h"

namespace cc {

struct WhittedPacket {
    // One ray of a tree: trace(ray, level, continued, inside, ·, depth) of the recursion.
    struct Node {
        Ray ray;
        int level = 0;
        bool continued = false;
        int depth = 0;
        int sample = 0;  // the camera sample (lane) whose tree it is in
        InteriorList inside;
        // Set once traced: the colour, or the terms that make it with the children's colours.
        bool shaded = false;
        Rgb result;
        SurfaceHit hit;
        Vec3 N;                // facing the viewer
        Rgb local;             // ambient and lights
        int transmitted = -1;  // the children, or -1
        int reflected = -1;
        bool total_internal_reflection = false;
        Rgb fil;
        bool faded = false;
        Rgb fade;
        Rgb refl;
    };
    // One shadow ray through the transparent surfaces it crosses (filtered_light()).
    struct Chain {
        int node = 0;
        Rgb light;
        Vec3 o, L;
        double remaining = 0;
        bool own_list = false;
        InteriorList own;
    };

    // Nodes [0, size) are the packet's; the vector never shrinks, so each node's list keeps
    // its storage from packet to packet.
    int add() {
        if (size == static_cast<int>(nodes.size())) nodes.emplace_back();
        Node& n = nodes[static_cast<std::size_t>(size)];
        n.shaded = false;
        n.result = {};
        n.local = {};
        n.transmitted = n.reflected = -1;
        n.total_internal_reflection = n.faded = false;
        return size++;
    }
    int add_chain() {
        if (chains_size == static_cast<int>(chains.size())) chains.emplace_back();
        chains[static_cast<std::size_t>(chains_size)].own_list = false;
        return chains_size++;
    }

    std::vector<Node> nodes;
    int size = 0;
    std::array<RayCounts, 16> samples;  // each camera sample's rays
    std::vector<int> level;             // the nodes of the level being shaded
    // Per hit of the level and light, its arrival (as fields: an optional's copy stalls).
    struct Arrival {
        Vec3 to_light;
        double distance = 0;
        Rgb intensity;
        bool reaches = false;
    };
    std::vector<Arrival> arrivals;
    PointLanes points;
    ArrivalLanes lanes;
    std::vector<int> chain_of;  // the arrival's chain, or -1
    std::vector<Chain> chains;
    int chains_size = 0;
    std::vector<int> active, next;
    // The camera's interiors for the last origin seen (a pinhole camera has one), and the tracer
    // (WhittedTracer::instance_) whose scene they are of: 0 for none.
    std::uint64_t camera_owner = 0;
    Vec3 camera_origin;
    InteriorList camera_inside;
};

std::uint64_t WhittedTracer::next_instance() {
    static std::atomic<std::uint64_t> last{0};
    return ++last;
}

void WhittedTracer::trace_packet(const Ray* rays, int count, Rgb* out, RayCounts& counts) const {
    thread_local WhittedPacket packet;
    if (!trace_trees(rays, count, packet)) {
        for (int k = 0; k < count; ++k) out[k] = trace_primary(rays[k], counts);
        return;
    }
    for (int k = 0; k < count; ++k) {
        out[k] = packet.nodes[static_cast<std::size_t>(k)].result;
        counts += packet.samples[static_cast<std::size_t>(k)];
    }
}

bool WhittedTracer::trace_trees(const Ray* rays, int count, WhittedPacket& P) const {
    P.size = 0;
    P.samples.fill({});
    for (int k = 0; k < count; ++k) {
        const int i = P.add();
        WhittedPacket::Node& n = P.nodes[static_cast<std::size_t>(i)];
        n.ray = rays[k];
        n.level = 0;
        n.continued = false;
        n.depth = 0;
        n.sample = k;
        if (P.camera_owner != instance_ || !(P.camera_origin == rays[k].origin)) {
            camera_interiors(rays[k].origin, P.camera_inside);
            P.camera_origin = rays[k].origin;
            P.camera_owner = instance_;
        }
        n.inside = P.camera_inside;
    }
    std::array<Ray, 16> rays16;
    std::array<RayInterval, 16> ranges16;
    ranges16.fill({kMinHitDistance, kMaxDistance});
    std::array<std::optional<SurfaceHit>, 16> hits;
    std::array<int, 16> of;
    for (int begin = 0; begin < P.size;) {
        const int end = P.size;
        // trace(): black at max_trace_level; the budget and the nesting checked first.
        P.level.clear();
        for (int i = begin; i < end; ++i) {
            const WhittedPacket::Node& n = P.nodes[static_cast<std::size_t>(i)];
            if (n.level >= scene_.max_trace_level) continue;
            if (!within_budget(P.samples[static_cast<std::size_t>(n.sample)])) return false;
            if (n.depth > kMaxRayDepth) return false;
            P.level.push_back(i);
        }
        std::size_t shaded = 0;
        for (std::size_t g = 0; g < P.level.size(); g += 16) {
            const int m = static_cast<int>(std::min<std::size_t>(16, P.level.size() - g));
            for (int k = 0; k < m; ++k) {
                of[static_cast<std::size_t>(k)] = P.level[g + static_cast<std::size_t>(k)];
                rays16[static_cast<std::size_t>(k)] =
                    P.nodes[static_cast<std::size_t>(of[static_cast<std::size_t>(k)])].ray;
            }
            // Coherent only at the camera (engine/embree_scene.h).
            geometry_.intersect16(rays16.data(), m, ranges16.data(), hits.data(), begin == 0);
            for (int k = 0; k < m; ++k) {
                const int i = of[static_cast<std::size_t>(k)];
                WhittedPacket::Node& n = P.nodes[static_cast<std::size_t>(i)];
                if (!hits[static_cast<std::size_t>(k)]) {
                    n.result = background_;
                    continue;
                }
                n.hit = *hits[static_cast<std::size_t>(k)];
                n.shaded = true;
                P.level[shaded++] = i;  // the level's hits, in order
            }
        }
        P.level.resize(shaded);
        if (!shade_level(P)) return false;
        if (P.size > kMaxPacketRays) return false;
        begin = end;
    }
    // Each colour from its children's, which come after it.
    for (int i = P.size - 1; i >= 0; --i) {
        WhittedPacket::Node& n = P.nodes[static_cast<std::size_t>(i)];
        if (!n.shaded) continue;
        Rgb color = n.local;
        if (n.transmitted >= 0) {
            Rgb seen = P.nodes[static_cast<std::size_t>(n.transmitted)].result;
            if (n.faded) seen = seen * n.fade;
            color += n.total_internal_reflection ? seen : n.fil * seen;
        }
        if (n.reflected >= 0)
            color += n.refl * P.nodes[static_cast<std::size_t>(n.reflected)].result;
        n.result = color;
    }
    return true;
}

bool WhittedTracer::shade_level(WhittedPacket& P) const {
    // The lights' arrivals at every hit, 16 hits at a time as lanes (the arithmetic of
    // arrival(), engine/lanes.h), and a shadow chain for each that casts shadows on the front
    // side (DirectLighting::arrival_light sees the light only there).
    const std::size_t L = lights_.size();
    P.arrivals.resize(P.level.size() * L);
    P.chain_of.resize(P.level.size() * L);
    P.chains_size = 0;
    for (std::size_t g = 0; g < P.level.size(); g += kLanes) {
        const std::size_t m = std::min<std::size_t>(kLanes, P.level.size() - g);
        bool any = false;
        for (std::size_t k = 0; k < static_cast<std::size_t>(kLanes); ++k) {
            P.points.present[k] = false;
            if (k >= m) continue;
            WhittedPacket::Node& n = P.nodes[static_cast<std::size_t>(P.level[g + k])];
            const Material& mat = scene_.materials[scene_.objects[n.hit.object].material];
            const Material& lit = lit_[scene_.objects[n.hit.object].material];
            const Vec3& D = n.ray.direction;
            n.N = dot(n.hit.normal, D) > 0 ? -n.hit.normal : n.hit.normal;
            if (lit.ambient && ambient_light_) n.local += *lit.ambient * *ambient_light_;
            // Lights only where the material has a lit term (shade()).
            P.points.present[k] = mat.diffuse || mat.highlight || mat.glossy || mat.measured;
            // A lane without a point keeps a previous one: finite.
            if (P.points.present[k]) P.points.p.set(static_cast<int>(k), n.hit.point);
            any = any || P.points.present[k];
        }
        for (std::size_t l = 0; l < L; ++l) {
            if (any) {
                std::visit(
                    [&](const auto& source) {
                        if constexpr (!std::decay_t<decltype(source)>::kSampled) {
                            source.arrivals(P.points, P.lanes);
                        }
                    },
                    lights_[l].source);
            }
            for (std::size_t k = 0; k < m; ++k) {
                const std::size_t e = (g + k) * L + l;
                WhittedPacket::Arrival& a = P.arrivals[e];
                int& chain = P.chain_of[e];
                chain = -1;
                a.reaches = P.points.present[k] && P.lanes.reaches[k];
                if (!a.reaches) continue;
                a.to_light = P.lanes.to_light.at(static_cast<int>(k));
                a.distance = P.lanes.distance[k];
                a.intensity = {P.lanes.r[k], P.lanes.g[k], P.lanes.b[k]};
                const WhittedPacket::Node& n = P.nodes[static_cast<std::size_t>(P.level[g + k])];
                if (!lights_[l].light->shadows || !(dot(n.N, a.to_light) >= kFrontSideThreshold))
                    continue;
                chain = P.add_chain();
                WhittedPacket::Chain& c = P.chains[static_cast<std::size_t>(chain)];
                c.node = P.level[g + k];
                // From the lanes, not from `a`: a load of the fields just stored stalls.
                c.light = {P.lanes.r[k], P.lanes.g[k], P.lanes.b[k]};
                c.o = n.hit.point;
                c.L = P.lanes.to_light.at(static_cast<int>(k));
                c.remaining = P.lanes.distance[k];
            }
        }
    }
    if (!trace_shadow_chains(P)) return false;
    for (std::size_t j = 0; j < P.level.size(); ++j) {
        const int i = P.level[j];
        {
            WhittedPacket::Node& n = P.nodes[static_cast<std::size_t>(i)];
            const Material& lit = lit_[scene_.objects[n.hit.object].material];
            for (std::size_t l = 0; l < L; ++l) {
                const WhittedPacket::Arrival& e = P.arrivals[j * L + l];
                if (!e.reaches) continue;
                const int chain = P.chain_of[j * L + l];
                const LightArrival a{e.to_light, e.distance, e.intensity};
                n.local += lighting_.arrival_light(
                    lit, *lights_[l].light, n.N, n.ray.direction, a, [&](const LightArrival&) {
                        return P.chains[static_cast<std::size_t>(chain)].light;
                    });
            }
        }
        spawn(P, i);
    }
    return true;
}

bool WhittedTracer::trace_shadow_chains(WhittedPacket& P) const {
    P.active.clear();
    for (int c = 0; c < P.chains_size; ++c) P.active.push_back(c);
    std::array<Ray, 16> rays;
    std::array<RayInterval, 16> ranges;
    std::array<std::optional<SurfaceHit>, 16> hits;
    std::array<int, 16> of;
    while (!P.active.empty()) {
        P.next.clear();
        int m = 0;
        const auto flush = [&] {
            geometry_.intersect16(rays.data(), m, ranges.data(), hits.data(), false);
            for (int k = 0; k < m; ++k) {
                WhittedPacket::Chain& c = P.chains[static_cast<std::size_t>(of[k])];
                const auto& hit = hits[static_cast<std::size_t>(k)];
                if (!hit) continue;  // the light as it is
                const Material& mat = scene_.materials[scene_.objects[hit->object].material];
                if (!mat.transmission) {
                    c.light = {};
                    continue;
                }
                const InteriorList& inside = P.nodes[static_cast<std::size_t>(c.node)].inside;
                Rgb k_ = filter_colour(*mat.transmission);
                const auto& f = fade(hit->object);
                const bool in_it = contains(c.own_list ? c.own : inside, hit->object);
                if (f && in_it) k_ = k_ * fade_factor(*f, hit->t);
                c.light = c.light * k_;
                if (!(c.light.r < 1e-10 && c.light.g < 1e-10 && c.light.b < 1e-10)) {
                    if (!c.own_list) {
                        c.own = inside;
                        c.own_list = true;
                    }
                    if (in_it) {
                        c.own.erase(std::find(c.own.begin(), c.own.end(), hit->object));
                    } else {
                        c.own.push_back(hit->object);
                    }
                }
                c.o = hit->point;
                c.remaining -= hit->t;
                P.next.push_back(of[k]);
            }
            m = 0;
        };
        for (const int ci : P.active) {
            WhittedPacket::Chain& c = P.chains[static_cast<std::size_t>(ci)];
            RayCounts& sample = P.samples[static_cast<std::size_t>(
                P.nodes[static_cast<std::size_t>(c.node)].sample)];
            ++sample.shadow;
            if (!within_budget(sample)) return false;
            const RayInterval range = shadow_interval(c.o, c.remaining);
            if (!(range.t_min < range.t_max)) continue;
            of[static_cast<std::size_t>(m)] = ci;
            rays[static_cast<std::size_t>(m)] = {c.o, c.L};
            ranges[static_cast<std::size_t>(m)] = range;
            if (++m == 16) flush();
        }
        if (m > 0) flush();
        std::swap(P.active, P.next);
    }
    return true;
}

void WhittedTracer::spawn(WhittedPacket& P, int i) const {
    // shade()'s secondary rays, in its order: transmitted, then reflected.
    const auto node = [&]() -> WhittedPacket::Node& {
        return P.nodes[static_cast<std::size_t>(i)];
    };
    const int object = node().hit.object;
    const Material& m = scene_.materials[scene_.objects[object].material];
    // No secondary ray: nothing to compute (not even the mirrored direction, a square root and
    // a division).
    if (!m.transmission && !m.mirror && !m.fresnel_mirror) return;
    const Vec3 D = node().ray.direction;
    const Vec3 N = node().N;
    const Vec3 p = node().hit.point;
    const int level = node().continued ? node().level : node().level + 1;
    RayCounts& sample = P.samples[static_cast<std::size_t>(node().sample)];
    const double c = -dot(D, N);
    const std::optional<Rgb> refl = reflectance(m, node().inside, object, c);
    const Vec3 mirrored = normalize(D - N * (2 * dot(D, N)));
    const auto child = [&](const Vec3& direction, bool continued) {
        const int k = P.add();
        WhittedPacket::Node& n = P.nodes[static_cast<std::size_t>(k)];
        const WhittedPacket::Node& parent = node();
        n.ray = {p, direction};
        n.level = level;
        n.continued = continued;
        n.depth = parent.depth + 1;
        n.sample = parent.sample;
        return k;
    };
    bool total_internal_reflection = false;
    if (m.transmission) {
        const Rgb fil = transmitted_filter(*m.transmission, refl);
        if (spawns_transmitted(fil)) {
            ++sample.transmitted;
            const int k = child(D, false);
            WhittedPacket::Node& t = P.nodes[static_cast<std::size_t>(k)];
            const double eta = pass_surface_into(
                node().inside, object, [&](int o) { return ior(o); }, t.inside);
            if (is_continuation(eta)) {
                t.continued = true;
            } else if (const auto T = refract(D, N, eta)) {
                t.ray.direction = *T;
            } else {
                total_internal_reflection = true;
                t.ray.direction = mirrored;
                t.inside = node().inside;
            }
            WhittedPacket::Node& n = node();
            n.transmitted = k;
            n.fil = fil;
            n.total_internal_reflection = total_internal_reflection;
            const auto& f = fade(object);
            if (f && contains(n.inside, object)) {
                n.faded = true;
                n.fade = fade_factor(*f, n.hit.t);
            }
        }
    }
    if (!total_internal_reflection && refl && !refl->is_black() && (terms_ & kTermMirror)) {
        ++sample.reflection;
        const int k = child(mirrored, false);
        P.nodes[static_cast<std::size_t>(k)].inside = node().inside;
        node().reflected = k;
        node().refl = *refl;
    }
}

}  // namespace cc
