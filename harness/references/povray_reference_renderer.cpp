// POV-Ray as a ReferenceRenderer: the scenes' references rendered by several POV-Ray processes
// at once, one per core, each with the threads left to it, so the machine is busy but not
// oversubscribed. POV-Ray's image does not depend on its thread count (docs/povray-facts.md §1.4;
// the drift tests re-render every reference and find no difference).
#include <algorithm>
#include <atomic>
#include <thread>

#include "exporters/povray/povray_exporter.h"
#include "harness/references/povray_renderer.h"
#include "harness/references/reference_renderer.h"

namespace cc {
namespace {

class PovrayReferenceRenderer final : public ReferenceRenderer {
  public:
    explicit PovrayReferenceRenderer(const ReferenceRendererSettings& s) : settings_(s) {
        options_.executable = s.povray;
        options_.timeout = s.timeout;
    }

    nlohmann::json inputs() override {
        return {{"renderer_version", povray_version(options_)},
                {"exporter_version", kPovrayExporterVersion}};
    }

    std::vector<ReferenceOutcome> render(const std::vector<const Scene*>& scenes,
                                         const std::function<void(const std::string&)>& step,
                                         const std::vector<const Reference*>& held_to) override {
        const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        const int jobs = settings_.jobs > 0 ? settings_.jobs : cores;
        const int workers = std::clamp(static_cast<int>(scenes.size()), 1, jobs);
        PovrayOptions options = options_;
        options.threads = std::max(1, cores / workers);
        std::vector<ReferenceOutcome> outcomes(scenes.size());
        std::atomic<std::size_t> next{0};
        const auto work = [&] {
            for (std::size_t i = next++; i < scenes.size(); i = next++) {
                if (step) step(scenes[i]->source.stem().string() + ": povray");
                // A drift check renders at the committed reference's k: the image it must
                // reproduce was made at that k.
                const double k =
                    held_to.empty() ? 0 : held_to[i]->provenance.value("light_scale_k", 0.0);
                try {
                    outcomes[i].reference =
                        RenderedReference{render_povray_reference(*scenes[i], options, k),
                                          std::nullopt, std::nullopt};
                } catch (const UnsupportedFeature& e) {
                    outcomes[i].failure =
                        std::string("cannot export to POV-Ray exactly: ") + e.what();
                } catch (const std::exception& e) {
                    outcomes[i].failure = e.what();
                }
            }
        };
        std::vector<std::jthread> pool;
        for (int w = 1; w < workers; ++w) pool.emplace_back(work);
        work();
        return outcomes;
    }

    int steps(const Scene&) const override { return 1; }

    // A re-render must reproduce the committed 16-bit image exactly: any difference beyond one
    // encoding step is drift.
    double drift_bound(const Reference& committed) const override {
        return committed.provenance.value("encoding_step", 0.0);
    }

  private:
    ReferenceRendererSettings settings_;
    PovrayOptions options_;
};

}  // namespace

std::unique_ptr<ReferenceRenderer> make_povray_reference_renderer(
    const ReferenceRendererSettings& settings) {
    return std::make_unique<PovrayReferenceRenderer>(settings);
}

}  // namespace cc
