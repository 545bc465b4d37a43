#include "harness/bench/bare_embree.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <functional>
#include <variant>

#include "engine/embree_scene.h"
#include "engine/integrator.h"
#include "engine/packet_observer.h"
#include "harness/bench/measure.h"

namespace cc {
namespace {

// One call render() made: a primary packet (intersect16), the origins of the shadow packets that
// follow it (set_shadow_origins), or one of those shadow packets (occluded16).
struct PrimaryPacket {
    int count = 0;
    std::array<Ray, 16> rays;
    double t_min = 0, t_max = 0;
};
struct ShadowPacketTargets {
    int count = 0;
    ShadowTargets targets;
};
using RecordedPacket = std::variant<PrimaryPacket, ShadowOrigins, ShadowPacketTargets>;

// Each rendering thread's packets, in the order its tiles traced them.
class PacketRecorder final : public PacketObserver {
  public:
    void primary_packet(const Ray* rays, int count, double t_min, double t_max) override {
        PrimaryPacket p;
        p.count = count;
        std::copy_n(rays, count, p.rays.begin());
        p.t_min = t_min;
        p.t_max = t_max;
        packets_.local().emplace_back(p);
    }
    void shadow_origins(const ShadowOrigins& origins) override {
        packets_.local().emplace_back(origins);
    }
    void shadow_packet(const ShadowTargets& targets, int count) override {
        packets_.local().emplace_back(ShadowPacketTargets{count, targets});
    }
    // Every packet recorded since the last call, thread by thread; clears the recording.
    std::vector<RecordedPacket> take() {
        std::vector<RecordedPacket> all;
        for (auto& v : packets_) {
            all.insert(all.end(), v.begin(), v.end());
            v.clear();
        }
        return all;
    }

  private:
    tbb::enumerable_thread_specific<std::vector<RecordedPacket>> packets_;
};

// Reads one byte of every cache line in [first, last): the lines are in cache afterwards.
void load_into_cache(const RecordedPacket* first, const RecordedPacket* last) {
    const auto* begin = reinterpret_cast<const volatile unsigned char*>(first);
    const auto* end = reinterpret_cast<const volatile unsigned char*>(last);
    for (const volatile unsigned char* p = begin; p < end; p += 64) (void)*p;
}

}  // namespace

BareEmbree bare_embree(const Scene& s, int threads, int runs) {
    BareEmbree out;
    for (const Light& l : s.lights) {
        if (is_sampled_light(l) && l.shadows) {
            out.left_out.push_back("sampled light " + l.name +
                                   "'s shadow rays (traced one by one, not counted)");
        }
    }
    if (s.max_trace_level > 1 &&
        std::any_of(s.objects.begin(), s.objects.end(), [&](const auto& obj) {
            return s.materials[obj.material].mirror.has_value();
        })) {
        out.left_out.push_back("mirror reflections and their shadow rays");
    }
    const EmbreeScene g(s);
    tbb::task_arena arena(threads > 0 ? threads : tbb::info::default_concurrency());
    arena.initialize();
    PacketRecorder recorder;
    RenderOptions record;
    record.threads = threads;
    record.observer = &recorder;
    const auto run_count = static_cast<std::size_t>(std::max(1, runs));
    std::vector<double> run_seconds(run_count, 0.0), engine_run_seconds(run_count, 0.0);
    RenderOptions timed;
    timed.threads = threads;
    constexpr int kTile = kRenderTile;  // a band is whole rows of tiles
    // Bands as large as memory comfortably allows (a packet is under 1 KB): each band's render
    // pays a fixed cost a whole frame pays once (waking the threads; the 2 MB pages of the image
    // its rows touch are zeroed whole), about 0.3 ms here, so many small bands would overstate
    // the engine's time (11 bands of complete-colored: about 5 %).
    constexpr std::size_t kPacketsPerBand = 131072;
    constexpr std::size_t kChunkBytes = 24 << 10;
    const int H = s.image.height;
    int band = 4 * kTile;  // the first band; later ones from its packet count
    for (int y0 = 0; y0 < H;) {
        record.rows = RowBand{y0, std::min(y0 + band, H)};
        (void)render(s, record);  // untimed: the rays, their hits and shadow packets
        const std::vector<RecordedPacket> packets = recorder.take();
        // A primary packet and the shadow packets after it replay together, on one thread: the
        // shadow packets trace from the origins set after that primary packet.
        std::vector<std::size_t> groups;
        for (std::size_t i = 0; i < packets.size(); ++i) {
            if (const auto* p = std::get_if<PrimaryPacket>(&packets[i])) {
                groups.push_back(i);
                out.primary += static_cast<std::uint64_t>(p->count);
            } else if (const auto* t = std::get_if<ShadowPacketTargets>(&packets[i])) {
                out.shadow += static_cast<std::uint64_t>(std::count(
                    t->targets.active.begin(), t->targets.active.begin() + t->count, true));
            }
        }
        groups.push_back(packets.size());
        // Timed: the Embree queries alone, chunk by chunk. The engine's rays live in registers
        // and L1 between their making and their tracing; recorded, they are about 4 KB per
        // primary packet of complete-colored, and streaming them from memory made a third of
        // that scene's replay time. So each chunk (whole groups, closed once it holds
        // kChunkBytes, so under that plus one group: 28 KB for complete-colored and for 16
        // lights, within a core's 32 KB L1 data cache) is read once untimed, then traced timed;
        // a run's figure is the traced time summed over the threads, divided by their number.
        std::vector<std::size_t> chunks{0};
        for (std::size_t k = 0, bytes = 0; k + 1 < groups.size(); ++k) {
            bytes += (groups[k + 1] - groups[k]) * sizeof(RecordedPacket);
            if (bytes >= kChunkBytes || k + 2 == groups.size()) {
                chunks.push_back(k + 1);
                bytes = 0;
            }
        }
        timed.rows = record.rows;
        for (std::size_t run = 0; run < run_count; ++run) {
            RenderStats stats;
            (void)render(s, timed, &stats);
            engine_run_seconds[run] += stats.seconds;
            tbb::enumerable_thread_specific<double> traced(0.0);
            arena.execute([&] {
                tbb::parallel_for(
                    tbb::blocked_range<std::size_t>(0, chunks.size() - 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                        ShadowPacket shadow;
                        std::array<bool, 16> blocked;
                        for (std::size_t c = r.begin(); c < r.end(); ++c) {
                            const std::size_t first = groups[chunks[c]],
                                              last = groups[chunks[c + 1]];
                            load_into_cache(packets.data() + first, packets.data() + last);
                            traced.local() += time_once([&] {
                                for (std::size_t i = first; i < last; ++i) {
                                    const RecordedPacket& p = packets[i];
                                    if (const auto* primary = std::get_if<PrimaryPacket>(&p)) {
                                        (void)g.count_hits16(primary->rays.data(), primary->count,
                                                             primary->t_min, primary->t_max);
                                    } else if (const auto* o = std::get_if<ShadowOrigins>(&p)) {
                                        g.set_shadow_origins(*o, shadow);
                                    } else {
                                        g.occluded16(shadow,
                                                     std::get<ShadowPacketTargets>(p).targets,
                                                     blocked.data());
                                    }
                                }
                            });
                        }
                    });
            });
            run_seconds[run] += traced.combine(std::plus<>()) / arena.max_concurrency();
        }
        // Later bands as tall as keeps about kPacketsPerBand packets in memory.
        const std::size_t per_tile_row = std::max<std::size_t>(
            1, packets.size() * kTile / static_cast<std::size_t>(record.rows->end - y0));
        y0 = record.rows->end;
        band = kTile * static_cast<int>(std::max<std::size_t>(1, kPacketsPerBand / per_tile_row));
    }
    out.seconds = summarize_seconds(run_seconds).median;
    out.engine_seconds = summarize_seconds(engine_run_seconds).median;
    std::vector<double> shares(run_count);
    for (std::size_t run = 0; run < run_count; ++run) {
        shares[run] = run_seconds[run] / engine_run_seconds[run];
    }
    out.share = summarize_seconds(shares);
    return out;
}

}  // namespace cc
