#include "harness/references/povray_renderer.h"

#include <cmath>
#include <cstdlib>
#include <regex>

#include "core/atomic_file.h"
#include "exporters/povray/povray_exporter.h"
#include "harness/compare/compare.h"
#include "harness/process/subprocess.h"
#include "harness/process/work_dir.h"
#include "image/image_io.h"

namespace cc {
namespace {

// POV-Ray never shells out: [Shellout Security] in the user povray.conf (HOME points at the work
// folder, so this is the one read). Its [File I/O Security] setting is asked for too, but has no
// effect in POV-Ray 3.7.0.10: with `restricted` in both the system and the user configuration a
// scene still writes to /tmp and /root and reads /etc/passwd (measured; the 3.7 Unix parser's
// io_settings loop compares with != and never matches). So writes are confined by the OS
// instead: POV-Ray runs with every mount read-only except its work folder (ProcessSpec).
constexpr const char* kPovrayConf =
    "[File I/O Security]\nrestricted\n[Shellout Security]\nforbidden\n"
    "[Permitted Paths]\nread+write = .\n";

struct PovrayRun {
    Image image;
    std::string command;
    double seconds = 0;
    PovrayTimes times;
};

// `antialias`: POV-Ray's anti-aliasing options; empty means -A (one ray at each pixel centre).
PovrayRun run_povray(const std::string& pov_text, int width, int height, bool exr,
                     const PovrayOptions& options, const WorkDir& dir,
                     const std::vector<std::string>& antialias = {}) {
    write_text_file(dir.path() / "scene.pov", pov_text);
    std::filesystem::create_directories(dir.path() / ".povray" / "3.7");
    write_text_file(dir.path() / ".povray" / "3.7" / "povray.conf", kPovrayConf);
    const std::string out = exr ? "out.exr" : "out.png";
    std::vector<std::string> argv = {options.executable,
                                     "+Iscene.pov",
                                     "+O" + out,
                                     "+W" + std::to_string(width),
                                     "+H" + std::to_string(height),
                                     "-D",
                                     "-V",
                                     options.statistics ? "+GS" : "-GS",
                                     "-GR"};
    if (antialias.empty()) {
        argv.insert(argv.end(), {"-A", "-J"});
    } else {
        argv.insert(argv.end(), antialias.begin(), antialias.end());
    }
    if (exr) {
        argv.push_back("+FE");
    } else {
        argv.push_back("+FN16");
        argv.push_back("File_Gamma=1.0");
    }
    if (options.threads > 0) argv.push_back("+WT" + std::to_string(options.threads));
    ProcessSpec spec;
    spec.argv = argv;
    spec.working_directory = dir.path();
    spec.env = {{"HOME", dir.path().string()}};
    spec.writable_only_under = dir.path();
    spec.timeout = options.timeout;
    const ProcessResult r = run_process(spec);
    if (!r.ok()) throw RendererFailure("povray " + r.describe());
    if (!std::filesystem::exists(dir.path() / out)) {
        throw RendererFailure("povray exited successfully but wrote no image; stderr:\n" +
                              r.stderr_text);
    }
    return {read_image(dir.path() / out), shell_quote(argv), r.seconds,
            parse_povray_times(r.stdout_text + r.stderr_text)};
}

double next_power_of_two_at_least(double v) {
    double k = 1;
    while (k < v) k *= 2;
    return k;
}

}  // namespace

PovrayTimes parse_povray_times(const std::string& text) {
    const auto seconds = [&](const char* label) {
        const std::regex re(std::string(label) + R"(:[^(\n]*\(([0-9.]+) seconds\))");
        std::smatch m;
        return std::regex_search(text, m, re) ? std::stod(m[1]) : -1.0;
    };
    return {seconds("Parse Time"), seconds("Bounding Time"), seconds("Trace Time")};
}

std::string povray_version(const PovrayOptions& options) {
    ProcessSpec spec;
    spec.argv = {options.executable, "--version"};
    spec.timeout = std::chrono::seconds(30);
    const WorkDir dir("povray-version");
    spec.env = {{"HOME", dir.path().string()}};
    const ProcessResult r = run_process(spec);
    if (r.outcome != ProcessResult::Outcome::kExited) {
        throw RendererFailure("povray " + r.describe());
    }
    static const std::regex version(R"(POV-Ray ([0-9]+\.[0-9]+\.[0-9]+(\.[0-9]+)?))");
    std::smatch m;
    const std::string text = r.stdout_text + r.stderr_text;
    if (!std::regex_search(text, m, version)) {
        throw RendererFailure("cannot read the POV-Ray version from: " + text.substr(0, 200));
    }
    return m[1];
}

Image box_filter(const Image& image, int n) {
    if (n == 1) return image;
    Image out(image.width / n, image.height / n);
    const double inv = 1.0 / (n * n);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            Rgb sum;
            for (int j = 0; j < n; ++j) {
                for (int i = 0; i < n; ++i) sum += image.at(x * n + i, y * n + j);
            }
            out.set(x, y, sum * inv);
        }
    }
    return out;
}

Image render_pov_text(const std::string& pov_text, int width, int height,
                      const PovrayOptions& options) {
    const WorkDir dir("povray");
    return run_povray(pov_text, width, height, false, options, dir).image;
}

PovrayImage render_povray_image(const Scene& scene, int width, int height,
                                const std::vector<std::string>& antialias,
                                const PovrayOptions& options, double k) {
    const WorkDir dir("povray");
    if (!(k > 0)) {
        const PovrayRun pre =
            run_povray(export_povray(scene).text, width, height, true, options, dir);
        k = next_power_of_two_at_least(max_value(pre.image) * 1.01);
    }
    PovrayRun run = run_povray(export_povray(scene, {1.0 / k}).text, width, height, false, options,
                               dir, antialias);
    for (float& v : run.image.pixels) v = static_cast<float>(v * k);
    return {std::move(run.image), run.seconds, run.command, k, run.times};
}

Reference render_povray_reference(const Scene& scene, const PovrayOptions& options, double k) {
    const std::string version = povray_version(options);
    const int n = scene.image.supersampling;
    const int W = scene.image.width * n, H = scene.image.height * n;
    const WorkDir dir("povray");

    nlohmann::json commands = nlohmann::json::array();
    if (!(k > 0)) {
        // Pre-pass in half-float EXR (unclamped) to find the image's maximum, then k.
        const PovrayRun pre = run_povray(export_povray(scene).text, W, H, true, options, dir);
        k = next_power_of_two_at_least(max_value(pre.image) * 1.01);
        commands.push_back(pre.command);
    }

    const PovrayExport scaled = export_povray(scene, {1.0 / k});
    PovrayRun run = run_povray(scaled.text, W, H, false, options, dir);
    for (float& v : run.image.pixels) v = static_cast<float>(v * k);
    commands.push_back(run.command);

    nlohmann::json approximations = nlohmann::json::array();
    for (const auto& a : scaled.approximations) {
        approximations.push_back({{"what", a.what}, {"relative_bound", a.relative_bound}});
    }
    nlohmann::json provenance = {
        {"renderer", "povray"},
        {"renderer_version", version},
        {"scene", scene.source.filename().string()},
        {"scene_sha256", scene.source_sha256},
        {"exporter_version", kPovrayExporterVersion},
        {"crosscheck_version", CROSSCHECK_VERSION},
        {"commands", commands},
        {"light_scale_k", k},
        {"encoding", "16-bit linear PNG x k" +
                         (n > 1 ? ", box-filtered " + std::to_string(n) + "x" + std::to_string(n)
                                : std::string())},
        {"encoding_step", k / 65535.0},
        {"supersampling", n},
        {"approximations", approximations},
    };
    return {box_filter(run.image, n), std::move(provenance)};
}

}  // namespace cc
