// Renders a scene with POV-Ray 3.7 as a per-pixel reference, at the best precision POV-Ray
// offers: 16-bit linear PNG (`+FN16 File_Gamma=1.0`, 65536 levels over [0, 1]). Images brighter
// than 1 are brought into range by scaling every light, the ambient light and the background by
// 1/k (exact: the model is linear in them) and multiplying back; k is a power of two found from
// a half-float OpenEXR pre-pass. Supersampled scenes render at N× the resolution without
// anti-aliasing and are box-filtered (docs/povray-facts.md §6).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "harness/store/reference_store.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

class ReferenceRenderer;
struct ReferenceRendererSettings;

struct PovrayOptions {
    std::string executable = "povray";
    std::chrono::seconds timeout{300};
    int threads = 0;  // 0: POV-Ray's default (every core)
    // +GS instead of -GS: POV-Ray prints its statistics, with its own times (PovrayTimes).
    bool statistics = false;
};

// POV-Ray's own account of a render's wall times, from its statistics (-1: not reported).
struct PovrayTimes {
    double parse = -1, bounding = -1, trace = -1;
};

// Reads "Parse Time", "Bounding Time" and "Trace Time" (their "(N seconds)") from POV-Ray's
// statistics output.
PovrayTimes parse_povray_times(const std::string& text);

// Thrown when POV-Ray is missing, fails, crashes or hangs; the message carries its stderr.
struct RendererFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// "3.7.0.10" from `povray --version`; throws RendererFailure when POV-Ray cannot be run.
std::string povray_version(const PovrayOptions& options);

// Renders `scene` with POV-Ray. The provenance records the renderer version, the exact command
// lines, the scene's inputs hash, the exporter version, the scale k, the encoding step (k/65535)
// and every approximation bound. With k > 0 (a drift check's: the committed reference's), the
// render is at that scale and the pre-pass that finds k is not run. Throws UnsupportedFeature
// (from the exporter) or RendererFailure.
Reference render_povray_reference(const Scene& scene, const PovrayOptions& options, double k = 0);

struct PovrayImage {
    Image image;
    double seconds = 0;  // wall time of the final POV-Ray run (parse, build and render)
    std::string command;
    double k = 1;       // the light scale used (see above)
    PovrayTimes times;  // of the final run, with PovrayOptions::statistics
};

// One POV-Ray render at width×height with the given anti-aliasing options (empty: -A), at the
// same 16-bit precision as the references. For the bench: POV-Ray's own speed/accuracy knobs.
PovrayImage render_povray_image(const Scene& scene, int width, int height,
                                const std::vector<std::string>& antialias,
                                const PovrayOptions& options, double k = 0);
// (k = 0: found by a half-float pre-pass, as for references.)

// Renders POV-Ray text as given, in the same sandbox as every reference (a fresh work folder,
// HOME there, file I/O restricted to it, no shell-outs). For tests of that sandbox.
Image render_pov_text(const std::string& pov_text, int width, int height,
                      const PovrayOptions& options);

// Box-filters N×N blocks: the mean of the N² sub-pixel samples.
Image box_filter(const Image& image, int n);

// This renderer behind the ReferenceRenderer interface (harness/references/reference_renderer.h).
std::unique_ptr<ReferenceRenderer> make_povray_reference_renderer(
    const ReferenceRendererSettings& settings);

}  // namespace cc
