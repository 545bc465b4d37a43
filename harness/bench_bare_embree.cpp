#include "harness/bench_bare_embree.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>

#include "engine/embree_scene.h"
#include "engine/integrator.h"
#include "engine/packet_observer.h"
#include "harness/bench_measure.h"

namespace cc {
namespace {

// One packet as render() traced it: primary (intersect16) or shadow (occluded16).
struct RecordedPacket {
    bool shadow = false;
    int count = 0;
    std::array<Ray, 16> rays;
    std::array<RayInterval, 16> ranges;  // primary: every lane the same
    std::array<bool, 16> active{};       // shadow only
    std::array<int, 16> from{};          // shadow only
};

// Each rendering thread's packets, in the order its tiles traced them.
class PacketRecorder final : public PacketObserver {
  public:
    void primary_packet(const Ray* rays, int count, double t_min, double t_max) override {
        RecordedPacket& p = packets_.local().emplace_back();
        p.count = count;
        std::copy_n(rays, count, p.rays.begin());
        p.ranges.fill({t_min, t_max});
    }
    void shadow_packet(const Ray* rays, const RayInterval* ranges, const bool* active, int count,
                       const int* from_object) override {
        RecordedPacket& p = packets_.local().emplace_back();
        p.shadow = true;
        p.count = count;
        std::copy_n(rays, count, p.rays.begin());
        std::copy_n(ranges, count, p.ranges.begin());
        std::copy_n(active, count, p.active.begin());
        std::copy_n(from_object, count, p.from.begin());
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

}  // namespace

BareEmbree bare_embree(const Scene& s, int threads, int runs) {
    BareEmbree out;
    for (const Light& l : s.lights) {
        if (std::holds_alternative<RectAreaLight>(l.kind) && l.shadows) {
            out.left_out.push_back("rect_area light " + l.name +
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
    constexpr int kTile = kRenderTile;              // a band is whole rows of tiles
    constexpr std::size_t kPacketsPerBand = 32768;  // ~36 MB
    const int H = s.image.height;
    int band = kTile;  // the first band; later ones from its packet count
    for (int y0 = 0; y0 < H;) {
        record.rows = RowBand{y0, std::min(y0 + band, H)};
        (void)render(s, record);  // untimed: the rays, their hits and shadow packets
        const std::vector<RecordedPacket> packets = recorder.take();
        for (const RecordedPacket& p : packets) {
            if (p.shadow) {
                out.shadow += static_cast<std::uint64_t>(
                    std::count(p.active.begin(), p.active.begin() + p.count, true));
            } else {
                out.primary += static_cast<std::uint64_t>(p.count);
            }
        }
        // Timed: the Embree queries alone, a tile's worth of packets per task.
        const std::size_t tiles =
            static_cast<std::size_t>((record.rows->end - y0 + kTile - 1) / kTile) *
            static_cast<std::size_t>((s.image.width + kTile - 1) / kTile);
        const std::size_t grain = std::max<std::size_t>(1, packets.size() / tiles);
        timed.rows = record.rows;
        for (std::size_t run = 0; run < run_count; ++run) {
            RenderStats stats;
            (void)render(s, timed, &stats);
            engine_run_seconds[run] += stats.seconds;
            run_seconds[run] += time_once([&] {
                arena.execute([&] {
                    tbb::parallel_for(
                        tbb::blocked_range<std::size_t>(0, packets.size(), grain),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                            std::array<bool, 16> blocked;
                            for (std::size_t i = r.begin(); i < r.end(); ++i) {
                                const RecordedPacket& p = packets[i];
                                if (p.shadow) {
                                    g.occluded16(p.rays.data(), p.ranges.data(), p.active.data(),
                                                 p.count, blocked.data(), p.from.data());
                                } else {
                                    (void)g.count_hits16(p.rays.data(), p.count, p.ranges[0].t_min,
                                                         p.ranges[0].t_max);
                                }
                            }
                        },
                        tbb::simple_partitioner());
                });
            });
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
