#include "harness/blender_renderer.h"

#include <cmath>
#include <regex>

#include "engine/atomic_file.h"
#include "engine/image_io.h"
#include "engine/sha256.h"
#include "exporters/blender/blender_exporter.h"
#include "harness/compare.h"
#include "harness/povray_renderer.h"  // RendererFailure
#include "harness/subprocess.h"
#include "harness/work_dir.h"

namespace cc {
namespace {

struct BlenderRun {
    Image image;
    std::string command;
    std::string log;  // Blender's stdout
};

// Blender's own frame time, " Time: MM:SS.ss (Saving: …)" on stdout; 0 when absent.
double reported_frame_seconds(const std::string& log) {
    static const std::regex time(R"( Time: ([0-9]+):([0-9]+\.[0-9]+) \(Saving)");
    std::smatch m;
    if (!std::regex_search(log, m, time)) return 0;
    return 60 * std::stod(m[1]) + std::stod(m[2]);
}

BlenderRun run_blender(const nlohmann::json& data, std::size_t light, const BlenderOptions& o,
                       const WorkDir& dir) {
    write_text_file(dir.path() / "data.json", data.dump() + "\n");
    std::filesystem::remove(dir.path() / "out.exr");
    const std::vector<std::string> argv = {
        // --disable-autoexec: no Python embedded in any .blend may run (Blender's default).
        o.executable,
        "-b",
        "--factory-startup",
        "--disable-autoexec",
        "--python-exit-code",
        "1",
        "-P",
        o.script.string(),
        "--",
        "data.json",
        "out.exr",
        std::to_string(light)};
    ProcessSpec spec;
    spec.argv = argv;
    spec.working_directory = dir.path();
    // As POV-Ray: Blender may write only inside its work folder (its temporary files too).
    spec.env = {{"HOME", dir.path().string()}, {"TMPDIR", dir.path().string()}};
    spec.writable_only_under = dir.path();
    spec.timeout = o.timeout;
    const ProcessResult r = run_process(spec);
    if (!r.ok()) throw RendererFailure("blender " + r.describe());
    if (!std::filesystem::exists(dir.path() / "out.exr")) {
        throw RendererFailure("blender exited successfully but wrote no image; stderr:\n" +
                              r.stderr_text);
    }
    return {read_image(dir.path() / "out.exr"), shell_quote(argv), r.stdout_text};
}

}  // namespace

std::string blender_version(const BlenderOptions& options) {
    const WorkDir dir("blender-version");
    ProcessSpec spec;
    spec.argv = {options.executable, "--factory-startup", "--version"};
    spec.timeout = std::chrono::seconds(60);
    spec.env = {{"HOME", dir.path().string()}};
    const ProcessResult r = run_process(spec);
    if (!r.ok()) throw RendererFailure("blender " + r.describe());
    static const std::regex version(R"(Blender ([0-9]+\.[0-9]+\.[0-9]+))");
    std::smatch m;
    const std::string text = r.stdout_text + r.stderr_text;
    if (!std::regex_search(text, m, version)) {
        throw RendererFailure("cannot read the Blender version from: " + text.substr(0, 200));
    }
    return m[1];
}

std::string blender_script_sha256(const BlenderOptions& options) {
    try {
        return sha256_hex(read_file_bytes(options.script));
    } catch (const std::exception&) {
        throw RendererFailure("cannot read the Blender script " + options.script.string());
    }
}

std::filesystem::path variance_path(const ReferencePaths& paths) {
    auto p = paths.image;
    p.replace_extension(".variance.exr");
    return p;
}

BlenderReference render_blender_reference(const Scene& scene, const BlenderOptions& options) {
    const std::string version = blender_version(options);
    const std::string script_hash = blender_script_sha256(options);
    const bool sampled = has_sampled_lights(scene);
    const int runs = sampled ? options.sampled_runs : 1;
    const int spp = sampled ? options.sampled_spp : 1;
    const WorkDir dir("blender");
    const std::size_t n = static_cast<std::size_t>(scene.image.width) * scene.image.height * 3;
    std::vector<double> mean(n, 0.0), variance(n, 0.0);
    nlohmann::json commands = nlohmann::json::array();
    export_blender(scene);  // refuses before anything runs
    for (std::size_t light = 0; light < scene.lights.size(); ++light) {
        std::vector<double> sum(n, 0.0), sum2(n, 0.0);
        for (int run = 0; run < runs; ++run) {
            const nlohmann::json data = export_blender(scene, {spp, sampled ? run + 1 : 0});
            BlenderRun r = run_blender(data, light, options, dir);
            if (r.image.width != scene.image.width || r.image.height != scene.image.height) {
                throw RendererFailure("blender wrote an image of the wrong size");
            }
            commands.push_back(r.command + "  # light " + std::to_string(light) + ", seed " +
                               std::to_string(sampled ? run + 1 : 0));
            for (std::size_t i = 0; i < n; ++i) {
                sum[i] += r.image.pixels[i];
                sum2[i] += static_cast<double>(r.image.pixels[i]) * r.image.pixels[i];
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            const double m = sum[i] / runs;
            mean[i] += m;
            // Variance of the mean of `runs` independent renders: s²/runs.
            if (runs > 1) {
                variance[i] += std::max(0.0, (sum2[i] - runs * m * m) / (runs - 1)) / runs;
            }
        }
    }
    BlenderReference out;
    Image& image = out.reference.image;
    image = Image(scene.image.width, scene.image.height);
    for (std::size_t i = 0; i < n; ++i) image.pixels[i] = static_cast<float>(mean[i]);
    const double max = max_value(image);
    nlohmann::json provenance = {
        {"renderer", "blender"},
        {"renderer_version", version},
        {"scene", scene.source.filename().string()},
        {"scene_sha256", scene.source_sha256},
        {"exporter_version", kBlenderExporterVersion},
        {"script_sha256", script_hash},
        {"crosscheck_version", CROSSCHECK_VERSION},
        {"commands", commands},
        {"lights_rendered_separately", scene.lights.size()},
        {"encoding", "32-bit float OpenEXR, one Cycles render per light, summed in double"},
        {"samples_per_pixel", spp},
        {"runs", runs},
        {"approximations", nlohmann::json::array()},
    };
    if (sampled) {
        Image var(scene.image.width, scene.image.height);
        double max_sd = 0;
        for (std::size_t i = 0; i < n; ++i) {
            var.pixels[i] = static_cast<float>(variance[i]);
            max_sd = std::max(max_sd, std::sqrt(variance[i]));
        }
        // For a statistical reference the step is its largest standard error (the noise).
        provenance["encoding_step"] = max_sd;
        provenance["statistical"] = true;
        provenance["variance"] = "variance of the mean over the runs, per pixel and channel";
        out.variance = std::move(var);
    } else {
        provenance["encoding_step"] = kBlenderDeltaStep * max;
    }
    out.reference.provenance = std::move(provenance);
    return out;
}

CyclesImage render_cycles_image(const Scene& scene, const BlenderExportOptions& export_options,
                                const BlenderOptions& options) {
    const nlohmann::json data = export_blender(scene, export_options);  // refuses first
    const WorkDir dir("cycles");
    CyclesImage out;
    out.image = Image(scene.image.width, scene.image.height);
    std::vector<double> sum(out.image.pixels.size(), 0.0);
    for (std::size_t light = 0; light < scene.lights.size(); ++light) {
        const auto t0 = std::chrono::steady_clock::now();
        const BlenderRun r = run_blender(data, light, options, dir);
        out.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        out.frame_seconds += reported_frame_seconds(r.log);
        ++out.blender_runs;
        if (r.image.pixels.size() != sum.size()) {
            throw RendererFailure("blender wrote an image of the wrong size");
        }
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += r.image.pixels[i];
    }
    for (std::size_t i = 0; i < sum.size(); ++i) out.image.pixels[i] = static_cast<float>(sum[i]);
    return out;
}

void write_blender_reference(const ReferencePaths& paths, const BlenderReference& ref) {
    BlenderReference copy = ref;
    if (ref.variance) {
        std::filesystem::create_directories(paths.image.parent_path());
        const auto vp = variance_path(paths);
        write_image(*ref.variance, vp);
        copy.reference.provenance["variance_sha256"] = sha256_hex(read_file_bytes(vp));
    }
    write_reference(paths, copy.reference);
}

Image read_variance(const ReferencePaths& paths, const nlohmann::json& provenance) {
    const auto vp = variance_path(paths);
    std::string bytes;
    try {
        bytes = read_file_bytes(vp);
    } catch (const std::exception&) {
        throw std::runtime_error(vp.string() +
                                 ": the statistical reference's variance image is "
                                 "missing");
    }
    if (sha256_hex(bytes) != provenance.value("variance_sha256", "")) {
        throw std::runtime_error(vp.string() +
                                 ": variance image does not match its reference; regenerate");
    }
    return read_image(vp);
}

}  // namespace cc
