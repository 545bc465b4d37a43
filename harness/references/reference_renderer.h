// The reference renderers behind `refs`, `check` and `report`, as one small interface: adding a
// renderer is one implementation of it and one line in reference_renderer_kinds().
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "harness/store/reference_store.h"
#include "scene/scene.h"

namespace cc {

struct ReferenceRendererSettings {
    std::string povray = "povray";  // executables, looked up on PATH
    std::string blender = "blender";
    std::chrono::seconds timeout{300};  // per scene
    int jobs = 0;  // renderer processes at once where a renderer runs several; 0: one per core
    // For a drift check: a statistical reference need be rendered only as far as its first
    // seeded run (RenderedReference::first_run), which is what the check compares.
    bool drift_check = false;
};

class ReferenceRenderer {
  public:
    virtual ~ReferenceRenderer() = default;

    // The inputs every reference of this renderer depends on besides its scene (renderer,
    // exporter and script versions). A reference whose provenance holds all of them and the
    // scene's hash is current. May run the renderer (for its version); throws RendererFailure.
    virtual nlohmann::json inputs() = 0;

    // The inputs of one scene's reference besides its hash and inputs(): how it samples, for a
    // renderer whose sample counts are settings. Each key is compared with the provenance's.
    virtual nlohmann::json scene_inputs(const Scene& scene) const {
        (void)scene;
        return nlohmann::json::object();
    }

    // The references of `scenes`, in order: each, or why it could not be made. `step` is called
    // with a label as each unit of work starts (progress), possibly from several threads. For a
    // drift check, `held_to` has the committed reference each re-render is compared with (empty
    // otherwise): a renderer may render as that one was made (POV-Ray at its light scale k,
    // without the pre-pass that found k).
    virtual std::vector<ReferenceOutcome> render(
        const std::vector<const Scene*>& scenes,
        const std::function<void(const std::string&)>& step,
        const std::vector<const Reference*>& held_to) = 0;

    // How many times render() calls `step` for `scene` (the progress count).
    virtual int steps(const Scene& scene) const = 0;

    // The largest difference a re-render may show against the committed reference: beyond it,
    // the reference has drifted.
    virtual double drift_bound(const Reference& committed) const = 0;
};

// One kind of reference renderer: its name (in meta.references and under references/), whether
// it reproduces a scene exactly, and how to make one.
struct ReferenceRendererKind {
    std::string_view name;
    // Throws UnsupportedFeature naming the feature the renderer cannot reproduce.
    void (*require_exact)(const Scene& scene);
    std::unique_ptr<ReferenceRenderer> (*make)(const ReferenceRendererSettings& settings);
};

// Every kind, in the order of kReferenceRendererNames.
const std::vector<ReferenceRendererKind>& reference_renderer_kinds();

// The kind named `name`; throws std::invalid_argument for an unknown name.
const ReferenceRendererKind& reference_renderer_kind(std::string_view name);

}  // namespace cc
