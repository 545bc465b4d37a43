#include "harness/bench_results.h"

#include <sys/stat.h>

#include <ctime>
#include <nlohmann/json.hpp>

#include "engine/scene_loader.h"
#include "engine/sha256.h"

namespace cc {
namespace {

using json = nlohmann::json;

std::string describe(const json& value) {
    std::string s = value.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

// A value of bench.json and its JSON pointer: every accessor checks the type it expects.
class Field {
  public:
    Field(const std::string& file, const json& value, std::string path)
        : file_(file), value_(value), path_(std::move(path)) {}

    [[noreturn]] void fail(const std::string& expected) const {
        throw SceneError(file_, path_, "got " + describe(value_) + ", expected " + expected);
    }

    const json& object() const {
        if (!value_.is_object()) fail("an object");
        return value_;
    }
    std::optional<Field> optional(const char* key) const {
        const json& o = object();
        const auto it = o.find(key);
        if (it == o.end()) return std::nullopt;
        return Field(file_, *it, path_ + "/" + key);
    }
    Field operator[](const char* key) const {
        auto f = optional(key);
        if (!f) throw SceneError(file_, path_, std::string("missing required key \"") + key + "\"");
        return *f;
    }
    std::vector<Field> array() const {
        if (!value_.is_array()) fail("an array");
        std::vector<Field> items;
        for (std::size_t i = 0; i < value_.size(); ++i) {
            items.emplace_back(file_, value_[i], path_ + "/" + std::to_string(i));
        }
        return items;
    }
    std::string string() const {
        if (!value_.is_string()) fail("a string");
        return value_.get<std::string>();
    }
    double number() const {
        if (!value_.is_number()) fail("a number");
        return value_.get<double>();
    }
    int integer() const {
        if (!value_.is_number_integer() || value_.get<long long>() < 0 ||
            value_.get<long long>() > 1 << 30) {
            fail("a non-negative integer");
        }
        return value_.get<int>();
    }
    bool boolean() const {
        if (!value_.is_boolean()) fail("true or false");
        return value_.get<bool>();
    }

  private:
    const std::string& file_;
    const json& value_;
    std::string path_;
};

template <typename T, typename Get>
void read_optional(const Field& f, const char* key, T& out, Get get) {
    if (auto v = f.optional(key)) out = get(*v);
}

const auto as_string = [](const Field& f) { return f.string(); };
const auto as_number = [](const Field& f) { return f.number(); };
const auto as_integer = [](const Field& f) { return f.integer(); };

BenchPoint read_point(const Field& f) {
    BenchPoint b;
    b.scene = f["scene"].string();
    b.method = f["method"].string();
    b.config = f["config"].string();
    b.median_seconds = f["median_s"].number();
    b.rms_error = f["rms_error"].number();
    read_optional(f, "reference", b.reference, as_string);
    read_optional(f, "runs", b.runs, as_integer);
    read_optional(f, "min_s", b.min_seconds, as_number);
    read_optional(f, "max_s", b.max_seconds, as_number);
    read_optional(f, "max_error", b.max_error, as_number);
    read_optional(f, "pareto", b.pareto, [](const Field& v) { return v.boolean(); });
    read_optional(f, "note", b.note, as_string);
    return b;
}

PerfFigure read_perf(const Field& f) {
    PerfFigure p;
    p.group = f["group"].string();
    p.what = f["what"].string();
    p.engine_seconds = f["engine_s"].number();
    p.other_seconds = f["other_s"].number();
    p.ratio = f["ratio"].number();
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
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {
        throw SceneError(file, "", std::string("malformed JSON: ") + e.what());
    }
    const Field root(file, doc, "");
    root.object();
    BenchRecord r;
    r.file = path;
    r.modified = modification_time(path);
    if (auto v = root.optional("crosscheck_bench")) {
        if (v->integer() != kBenchFormatVersion) {
            v->fail("bench format version " + std::to_string(kBenchFormatVersion));
        }
    }
    if (auto p = root.optional("provenance")) {
        r.has_provenance = true;
        BenchProvenance& pv = r.result.provenance;
        pv.date = (*p)["date"].string();
        pv.command = (*p)["command"].string();
        pv.threads = (*p)["threads"].integer();
        pv.runs = (*p)["runs"].integer();
        read_optional(*p, "crosscheck_version", pv.crosscheck_version, as_string);
    }
    for (const Field& f : root["points"].array()) r.result.points.push_back(read_point(f));
    if (auto skips = root.optional("skips")) {
        r.has_skips = true;
        for (const Field& f : skips->array()) {
            r.result.skips.push_back(
                {f["scene"].string(), f["method"].string(), f["reason"].string()});
        }
    }
    for (const Field& f : root["perf"].array()) r.result.perf.push_back(read_perf(f));
    return r;
}

}  // namespace cc
