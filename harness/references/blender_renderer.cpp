#include "harness/references/blender_renderer.h"

#include <cmath>
#include <cstdlib>
#include <regex>

#include "core/atomic_file.h"
#include "core/sha256.h"
#include "exporters/blender/blender_exporter.h"
#include "harness/compare/compare.h"
#include "harness/process/subprocess.h"
#include "harness/process/work_dir.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "image/image_io.h"

namespace cc {
namespace {

// Blender's own frame times, " Time: MM:SS.ss (Saving: …)" on stdout, one per render in order.
std::vector<double> reported_frame_seconds(const std::string& log) {
    static const std::regex time(R"( Time: ([0-9]+):([0-9]+\.[0-9]+) \(Saving)");
    std::vector<double> out;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), time); it != std::sregex_iterator();
         ++it) {
        out.push_back(60 * std::stod((*it)[1]) + std::stod((*it)[2]));
    }
    return out;
}

// What a job renders: one lamp, the environment's light (the script's "world" job: camera rays
// see black) or what camera rays see of the environment ("background": surfaces black).
enum class JobKind { kLamp, kWorld, kBackground };

// One Cycles render of a batch: `kind` (for a lamp, light `light`) of the exported data `data`
// (an index into the batch's data), named `label` in progress and messages.
struct BlenderJob {
    std::size_t data = 0;
    std::size_t light = 0;
    std::string label;
    JobKind kind = JobKind::kLamp;
};

// The Cycles lamps of a scene's lights (blender_exporter.h blender_lamps: one per light, one per
// emitting position cell of a light field), in the order of the exported data's "lights".
std::size_t lamps(const Scene& scene) {
    std::size_t n = 0;
    for (const Light& l : scene.lights) n += blender_lamps(l);
    return n;
}

// The number of seeded images a scene's lighting takes per seed: one per lamp, one for the
// environment's light. An environment scene's camera-seen background is one more image, at
// 1 spp: Cycles' directly seen background is deterministic only at 1 spp (docs/cycles-facts.md
// §2.4: its filter-table quirk moves ~1/1023 of the samples per axis by up to
// ½ px, which on a high-contrast map changes the mean of background pixels the engine looks up
// exactly; §5 item 5).
std::size_t light_jobs(const Scene& scene) {
    return lamps(scene) + (scene.environment ? 1 : 0);
}

// The kind of the job for light `light` of light_jobs(scene).
JobKind job_kind(const Scene& scene, std::size_t light) {
    return light < lamps(scene) ? JobKind::kLamp : JobKind::kWorld;
}

nlohmann::json job_light(const BlenderJob& job) {
    switch (job.kind) {
        case JobKind::kWorld:
            return "world";
        case JobKind::kBackground:
            return "background";
        case JobKind::kLamp:
            break;
    }
    return job.light;
}

// A job's label part naming what it renders: the light of lamp `lamp` (with the lamp's number
// among the light's when it has several), or the environment.
std::string light_label(const Scene& scene, std::size_t lamp) {
    for (const Light& l : scene.lights) {
        const std::size_t n = blender_lamps(l);
        if (lamp < n) {
            return "light " + l.name + (n > 1 ? ", lamp " + std::to_string(lamp + 1) : "");
        }
        lamp -= n;
    }
    return "environment";
}

// An environment map to write into the job folder under a plain file name.
struct BlenderFile {
    std::string name;
    const Image* image = nullptr;
};

// The environment map's file name in the job folder for the scene of index `scene`.
std::string environment_file(std::size_t scene) {
    return "environment" + std::to_string(scene) + ".exr";
}

struct BlenderBatch {
    std::vector<Image> images;          // one per job
    std::vector<double> frame_seconds;  // Blender's own, one per job (0 when not reported)
    std::string command;
    double seconds = 0;  // the whole process
};

// Runs every job in one Blender process: the script reads jobs.json, and for each job resets
// Blender to its factory state, builds the scene from data<d>.json and renders out<i>.exr.
// The environment maps are written there from the loaded scene (the texels the engine looks up),
// so Blender reads no file outside the folder.
BlenderBatch run_blender_batch(const std::vector<nlohmann::json>& data,
                               const std::vector<BlenderFile>& files,
                               const std::vector<BlenderJob>& jobs, const BlenderOptions& o,
                               std::chrono::seconds timeout,
                               const std::function<void(const std::string&)>& on_job) {
    const WorkDir dir("blender");
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t d = 0; d < data.size(); ++d) {
        write_text_file(dir.path() / ("data" + std::to_string(d) + ".json"), data[d].dump() + "\n");
    }
    for (const BlenderFile& f : files) write_image(*f.image, dir.path() / f.name);
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        list.push_back({{"data", "data" + std::to_string(jobs[i].data) + ".json"},
                        {"light", job_light(jobs[i])},
                        {"out", "out" + std::to_string(i) + ".exr"}});
    }
    write_text_file(
        dir.path() / "jobs.json",
        nlohmann::json{{"format", "crosscheck-blender-jobs"}, {"jobs", list}}.dump() + "\n");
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
        "jobs.json"};
    ProcessSpec spec;
    spec.argv = argv;
    spec.working_directory = dir.path();
    // As POV-Ray: Blender may write only inside its work folder (its temporary files too).
    spec.env = {{"HOME", dir.path().string()}, {"TMPDIR", dir.path().string()}};
    spec.writable_only_under = dir.path();
    spec.timeout = timeout;
    // The script announces each job as "crosscheck-blender: job I" before rendering it.
    static const std::string kJobLine = "crosscheck-blender: job ";
    std::size_t started = jobs.size();  // the job running last, for a failure's message
    spec.on_stdout_line = [&](const std::string& line) {
        if (line.rfind(kJobLine, 0) != 0) return;
        const std::size_t i = std::strtoul(line.c_str() + kJobLine.size(), nullptr, 10);
        if (i >= jobs.size()) return;
        started = i;
        if (on_job) on_job(jobs[i].label);
    };
    const ProcessResult r = run_process(spec);
    if (!r.ok()) {
        const std::string during = started < jobs.size()
                                       ? " (job " + std::to_string(started + 1) + " of " +
                                             std::to_string(jobs.size()) + ": " +
                                             jobs[started].label + ")"
                                       : "";
        throw RendererFailure("blender" + during + " " + r.describe());
    }
    BlenderBatch out;
    out.command = shell_quote(argv);
    out.seconds = r.seconds;
    out.frame_seconds = reported_frame_seconds(r.stdout_text);
    out.frame_seconds.resize(jobs.size(), 0.0);
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        const auto file = dir.path() / ("out" + std::to_string(i) + ".exr");
        if (!std::filesystem::exists(file)) {
            throw RendererFailure("blender exited successfully but wrote no image for " +
                                  jobs[i].label + "; stderr:\n" + r.stderr_text);
        }
        out.images.push_back(read_image(file));
    }
    return out;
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

namespace {

// A reference from its jobs' images (lights outer, seeds inner, as the jobs were listed): the
// mean over the seeds of each light, added over the lights in double precision; for sampled
// scenes also the variance of that mean.
RenderedReference assemble_reference(const Scene& scene, const std::vector<Image>& images,
                                     bool sampled, int runs, int spp,
                                     const nlohmann::json& provenance_base) {
    const std::size_t n = static_cast<std::size_t>(scene.image.width) * scene.image.height * 3;
    std::vector<double> mean(n, 0.0), variance(n, 0.0), first_run(n, 0.0);
    std::size_t job = 0;
    for (std::size_t light = 0; light < light_jobs(scene); ++light) {
        std::vector<double> sum(n, 0.0), sum2(n, 0.0);
        for (int run = 0; run < runs; ++run) {
            const Image& image = images[job++];
            if (image.width != scene.image.width || image.height != scene.image.height) {
                throw RendererFailure("blender wrote an image of the wrong size");
            }
            for (std::size_t i = 0; i < n; ++i) {
                sum[i] += image.pixels[i];
                sum2[i] += static_cast<double>(image.pixels[i]) * image.pixels[i];
            }
            if (run == 0) {
                for (std::size_t i = 0; i < n; ++i) first_run[i] += image.pixels[i];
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
    if (scene.environment) {  // the deterministic camera-seen background: no variance
        const Image& image = images[job++];
        if (image.width != scene.image.width || image.height != scene.image.height) {
            throw RendererFailure("blender wrote an image of the wrong size");
        }
        for (std::size_t i = 0; i < n; ++i) {
            mean[i] += image.pixels[i];
            first_run[i] += image.pixels[i];
        }
    }
    RenderedReference out;
    Image& image = out.reference.image;
    image = Image(scene.image.width, scene.image.height);
    for (std::size_t i = 0; i < n; ++i) image.pixels[i] = static_cast<float>(mean[i]);
    const double max = max_value(image);
    nlohmann::json provenance = provenance_base;
    provenance["scene"] = scene.source.filename().string();
    provenance["scene_sha256"] = scene.source_sha256;
    provenance["lights_rendered_separately"] = light_jobs(scene);
    if (scene.environment) {
        provenance["environment"] =
            "the environment's light rendered alone (no lamps, camera rays see black) with the "
            "runs' seeds and samples, plus what camera rays see of it alone at 1 spp (one "
            "deterministic render, no variance); each lamp with a black world; images added";
    }
    provenance["samples_per_pixel"] = spp;
    provenance["runs"] = runs;
    if (sampled) {
        Image first(scene.image.width, scene.image.height);
        for (std::size_t i = 0; i < n; ++i) first.pixels[i] = static_cast<float>(first_run[i]);
        // The image of seed 1 alone, lights and environment added as for the mean: what a
        // drift check re-renders.
        provenance["first_run_image"] = true;
        out.first_run = std::move(first);
    }
    if (runs > 1) {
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

// How a scene's reference samples: delta lights once at 1 spp, sampled lights over seeded runs.
struct Sampling {
    bool sampled;
    int runs, spp;
};

Sampling sampling(const Scene& scene, const BlenderOptions& options) {
    const bool sampled = has_sampled_lights(scene);
    const int spp = scene.environment ? options.environment_spp : options.sampled_spp;
    const int runs = options.first_run_only ? 1 : options.sampled_runs;
    return {sampled, sampled ? runs : 1, sampled ? spp : 1};
}

}  // namespace

nlohmann::json blender_sampling_inputs(const Scene& scene, const BlenderOptions& options) {
    const Sampling s = sampling(scene, options);
    nlohmann::json inputs = {{"samples_per_pixel", s.spp}, {"runs", s.runs}};
    if (s.sampled) inputs["first_run_image"] = true;
    return inputs;
}

int blender_reference_jobs(const Scene& scene, const BlenderOptions& options) {
    return static_cast<int>(light_jobs(scene)) * sampling(scene, options).runs +
           (scene.environment ? 1 : 0);
}

std::vector<ReferenceOutcome> render_blender_references(
    const std::vector<const Scene*>& scenes, const BlenderOptions& options,
    const std::function<void(const std::string&)>& on_job) {
    std::vector<ReferenceOutcome> outcomes(scenes.size());
    std::vector<nlohmann::json> data;
    std::vector<BlenderJob> jobs;
    std::vector<BlenderFile> files;
    std::vector<std::size_t> first_job(scenes.size(), 0);
    std::vector<std::size_t> batched;  // the scenes Blender renders
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        const Scene& scene = *scenes[s];
        try {
            export_blender(scene);  // refuses before anything runs
        } catch (const UnsupportedFeature& e) {
            outcomes[s].failure = std::string("cannot export to Blender exactly: ") + e.what();
            continue;
        }
        batched.push_back(s);
        const auto [sampled, runs, spp] = sampling(scene, options);
        const std::size_t first_data = data.size();
        BlenderExportOptions export_options;
        export_options.samples = spp;
        export_options.environment_file = environment_file(s);
        if (scene.environment)
            files.push_back({export_options.environment_file, &scene.environment->map});
        for (int run = 0; run < runs; ++run) {
            export_options.seed = sampled ? run + 1 : 0;
            data.push_back(export_blender(scene, export_options));
        }
        first_job[s] = jobs.size();
        const std::string name = scene.source.stem().string();
        for (std::size_t light = 0; light < light_jobs(scene); ++light) {
            for (int run = 0; run < runs; ++run) {
                jobs.push_back({first_data + static_cast<std::size_t>(run), light,
                                name + ": blender, " + light_label(scene, light) +
                                    (sampled ? ", seed " + std::to_string(run + 1) : ""),
                                job_kind(scene, light)});
            }
        }
        if (scene.environment) {
            export_options.samples = 1;
            export_options.seed = 0;
            data.push_back(export_blender(scene, export_options));
            jobs.push_back({data.size() - 1, 0, name + ": blender, environment seen by the camera",
                            JobKind::kBackground});
        }
    }
    if (batched.empty()) return outcomes;
    try {
        const std::string version = blender_version(options);
        const nlohmann::json base = {
            {"renderer", "blender"},
            {"renderer_version", version},
            {"exporter_version", kBlenderExporterVersion},
            {"script_sha256", blender_script_sha256(options)},
            {"crosscheck_version", CROSSCHECK_VERSION},
            {"encoding", "32-bit float OpenEXR, one Cycles render per light, summed in double"},
            {"approximations", nlohmann::json::array()},
        };
        const BlenderBatch batch =
            run_blender_batch(data, files, jobs, options,
                              options.timeout * static_cast<long>(batched.size()), on_job);
        for (const std::size_t s : batched) {
            const Scene& scene = *scenes[s];
            const Sampling how = sampling(scene, options);
            const auto begin = batch.images.begin() + static_cast<std::ptrdiff_t>(first_job[s]);
            const std::vector<Image> images(begin, begin + blender_reference_jobs(scene, options));
            nlohmann::json provenance = base;
            // The one Blender process, and which of its jobs made this reference.
            nlohmann::json own = nlohmann::json::array();
            double seconds = 0;  // Blender's own frame times (render and saving) of those jobs
            for (std::size_t j = first_job[s]; j < first_job[s] + images.size(); ++j) {
                own.push_back(jobs[j].label);
                seconds += batch.frame_seconds[j];
            }
            provenance["commands"] = {batch.command};
            provenance["jobs"] = own;
            if (how.sampled) provenance["blender_frame_seconds"] = seconds;
            try {
                outcomes[s].reference =
                    assemble_reference(scene, images, how.sampled, how.runs, how.spp, provenance);
            } catch (const RendererFailure& e) {
                outcomes[s].failure = e.what();
            }
        }
    } catch (const RendererFailure& e) {
        for (const std::size_t s : batched) outcomes[s].failure = e.what();
    }
    return outcomes;
}

RenderedReference render_blender_reference(const Scene& scene, const BlenderOptions& options) {
    export_blender(scene);  // throws UnsupportedFeature
    ReferenceOutcome outcome = std::move(render_blender_references({&scene}, options).front());
    if (!outcome.reference) throw RendererFailure(outcome.failure);
    return std::move(*outcome.reference);
}

CyclesImage render_cycles_image(const Scene& scene, const BlenderExportOptions& export_options,
                                const BlenderOptions& options) {
    BlenderExportOptions with_file = export_options;
    with_file.environment_file = environment_file(0);
    const nlohmann::json data = export_blender(scene, with_file);  // refuses first
    std::vector<BlenderJob> jobs;
    for (std::size_t light = 0; light < light_jobs(scene); ++light) {
        jobs.push_back({0, light,
                        scene.source.stem().string() + ": cycles, " + light_label(scene, light),
                        job_kind(scene, light)});
    }
    if (scene.environment) {
        jobs.push_back({0, 0,
                        scene.source.stem().string() + ": cycles, environment seen by the camera",
                        JobKind::kBackground});
    }
    std::vector<BlenderFile> files;
    if (scene.environment) files.push_back({with_file.environment_file, &scene.environment->map});
    const BlenderBatch batch = run_blender_batch({data}, files, jobs, options, options.timeout, {});
    CyclesImage out;
    out.image = Image(scene.image.width, scene.image.height);
    out.seconds = batch.seconds;
    out.blender_runs = 1;
    std::vector<double> sum(out.image.pixels.size(), 0.0);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        out.frame_seconds += batch.frame_seconds[j];
        if (batch.images[j].pixels.size() != sum.size()) {
            throw RendererFailure("blender wrote an image of the wrong size");
        }
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += batch.images[j].pixels[i];
    }
    for (std::size_t i = 0; i < sum.size(); ++i) out.image.pixels[i] = static_cast<float>(sum[i]);
    return out;
}

}  // namespace cc
