#include "harness/bench/results.h"

#include <sys/stat.h>

#include <ctime>
#include <nlohmann/json.hpp>

#include "core/sha256.h"
#include "scene/json_node.h"

namespace cc {
namespace {

using json = nlohmann::json;

// The reader's state for bench.json: its name, for messages.
struct BenchFile {
    std::string file;
};

using Field = JsonNode<BenchFile>;

// A required key. bench.json reports a missing one at the object that lacks it (the scene
// loader names the key's own pointer).
Field required(const Field& f, const char* key) {
    if (auto v = f.optional(key)) return *v;
    f.fail_here(std::string("missing required key \"") + key + "\"");
}

template <typename T, typename Get>
void read_optional(const Field& f, const char* key, T& out, Get get) {
    if (auto v = f.optional(key)) out = get(*v);
}

const auto as_string = [](const Field& f) { return f.string(); };
const auto as_number = [](const Field& f) { return f.number(); };
const auto as_integer = [](const Field& f) { return f.integer(0, 1 << 30); };
const auto as_boolean = [](const Field& f) { return f.boolean(); };

BenchPoint read_point(const Field& f) {
    BenchPoint b;
    b.scene = required(f, "scene").string();
    b.method = required(f, "method").string();
    b.config = required(f, "config").string();
    b.median_seconds = required(f, "median_s").number();
    b.rms_error = required(f, "rms_error").number();
    read_optional(f, "reference", b.reference, as_string);
    read_optional(f, "runs", b.runs, as_integer);
    read_optional(f, "min_s", b.min_seconds, as_number);
    read_optional(f, "max_s", b.max_seconds, as_number);
    read_optional(f, "max_error", b.max_error, as_number);
    read_optional(f, "pareto", b.pareto, as_boolean);
    read_optional(f, "note", b.note, as_string);
    read_optional(f, "frame_s", b.frame_seconds, as_number);
    read_optional(f, "within_tolerance", b.within_tolerance, as_boolean);
    read_optional(f, "stated", b.stated, as_boolean);
    read_optional(f, "scene_rms", b.scene_rms, as_number);
    return b;
}

BenchChoice read_choice(const Field& f) {
    BenchChoice c;
    c.scene = required(f, "scene").string();
    c.criterion = required(f, "criterion").string();
    c.tolerance = required(f, "tolerance").string();
    c.tolerance_rms = required(f, "tolerance_rms").number();
    c.reason = required(f, "reason").string();
    read_optional(f, "against", c.against, as_string);
    c.found = as_boolean(required(f, "found"));
    c.cheapest = required(f, "cheapest").string();
    c.cheapest_seconds = required(f, "cheapest_s").number();
    c.cheapest_rms = required(f, "cheapest_rms").number();
    c.has_stated = as_boolean(required(f, "has_stated"));
    c.stated = required(f, "stated").string();
    c.stated_seconds = required(f, "stated_s").number();
    c.stated_rms = required(f, "stated_rms").number();
    c.stated_within = as_boolean(required(f, "stated_within"));
    c.factor = required(f, "factor").number();
    const Field v = required(f, "verdict");
    try {
        c.verdict = stated_verdict_from_name(v.string());
    } catch (const std::invalid_argument&) {
        v.fail(
            "one of \"cheapest\", \"costlier\", \"misses\", \"none within\", \"no stated "
            "point\", \"no tolerance\"");
    }
    return c;
}

PerfFigure read_perf(const Field& f) {
    PerfFigure p;
    p.group = required(f, "group").string();
    p.what = required(f, "what").string();
    p.engine_seconds = required(f, "engine_s").number();
    p.other_seconds = required(f, "other_s").number();
    p.ratio = required(f, "ratio").number();
    read_optional(f, "note", p.note, as_string);
    return p;
}

std::string modification_time(const std::filesystem::path& file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) return "";
    std::tm tm{};
    ::gmtime_r(&st.st_mtime, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

}  // namespace

std::optional<BenchRecord> read_bench_results(const std::filesystem::path& dir) {
    const std::filesystem::path path = dir / "bench.json";
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return std::nullopt;
    const std::string file = path.string();
    std::string text;
    try {
        text = read_file_bytes(path);
    } catch (const std::exception& e) {
        throw SceneError(file, "", std::string("cannot read the bench results: ") + e.what());
    }
    const json doc = parse_json_document(text, file);
    BenchFile context{file};
    const Field root(doc, "", context);
    root.require_object();
    BenchRecord r;
    r.file = path;
    r.modified = modification_time(path);
    if (auto v = root.optional("crosscheck_bench")) {
        if (as_integer(*v) != kBenchFormatVersion) {
            v->fail("bench format version " + std::to_string(kBenchFormatVersion));
        }
    }
    if (auto p = root.optional("provenance")) {
        r.has_provenance = true;
        BenchProvenance& pv = r.result.provenance;
        pv.date = required(*p, "date").string();
        pv.command = required(*p, "command").string();
        pv.threads = as_integer(required(*p, "threads"));
        pv.runs = as_integer(required(*p, "runs"));
        read_optional(*p, "crosscheck_version", pv.crosscheck_version, as_string);
    }
    for (const Field& f : required(root, "points").array())
        r.result.points.push_back(read_point(f));
    if (auto skips = root.optional("skips")) {
        r.has_skips = true;
        for (const Field& f : skips->array()) {
            r.result.skips.push_back({required(f, "scene").string(), required(f, "method").string(),
                                      required(f, "reason").string()});
        }
    }
    for (const Field& f : required(root, "perf").array()) r.result.perf.push_back(read_perf(f));
    if (auto choices = root.optional("choices")) {
        for (const Field& f : choices->array()) r.result.choices.push_back(read_choice(f));
    }
    return r;
}

}  // namespace cc
