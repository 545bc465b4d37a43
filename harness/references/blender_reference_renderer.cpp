// Blender 3.4 Cycles as a ReferenceRenderer: every reference of a call — scenes × lights ×
// seeds — is one job of a single Blender process (harness/references/blender_renderer.h).
#include "harness/compare/compare.h"
#include "harness/references/blender_renderer.h"
#include "harness/references/reference_renderer.h"

namespace cc {
namespace {

class BlenderReferenceRenderer final : public ReferenceRenderer {
  public:
    explicit BlenderReferenceRenderer(const ReferenceRendererSettings& s) {
        options_.executable = s.blender;
        options_.timeout = s.timeout;
        options_.first_run_only = s.drift_check;
    }

    nlohmann::json inputs() override {
        return {{"renderer_version", blender_version(options_)},
                {"exporter_version", kBlenderExporterVersion},
                {"script_sha256", blender_script_sha256(options_)}};
    }

    nlohmann::json scene_inputs(const Scene& scene) const override {
        return blender_sampling_inputs(scene, options_);
    }

    std::vector<ReferenceOutcome> render(
        const std::vector<const Scene*>& scenes,
        const std::function<void(const std::string&)>& step,
        const std::vector<const Reference*>& /*held_to*/) override {
        // A drift check asks for the first seeded run only (first_run_only), as it was made.
        return render_blender_references(scenes, options_, step);
    }

    int steps(const Scene& scene) const override { return blender_reference_jobs(scene, options_); }

    // Cycles is deterministic for a given seed (docs/cycles-facts.md §2.1): a re-render must
    // reproduce the committed image to within float rounding of the sum, 1e-6 of the maximum, far
    // below the encoding step.
    double drift_bound(const Reference& committed) const override {
        return 1e-6 * max_value(committed.image);
    }

  private:
    BlenderOptions options_;
};

}  // namespace

std::unique_ptr<ReferenceRenderer> make_blender_reference_renderer(
    const ReferenceRendererSettings& settings) {
    return std::make_unique<BlenderReferenceRenderer>(settings);
}

}  // namespace cc
