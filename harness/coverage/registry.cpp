#include "harness/coverage/registry.h"

#include <regex>
#include <sstream>

#include "core/sha256.h"
#include "harness/process/subprocess.h"
#include "scene/json_node.h"
#include "scene/scene_features.h"

namespace cc {
// Named, not anonymous: a unity build may join this file with others of the same helpers.
namespace coverage_registry {

struct RegistryFile {
    std::string file;
};
using Field = JsonNode<RegistryFile>;

SceneSuite read_suite(const Field& f) {
    f.object({"folder", "renderer", "test", "how", "mark"});
    SceneSuite s;
    s.folder = f["folder"].non_empty_string();
    if (auto r = f.optional("renderer")) s.renderer = r->non_empty_string();
    s.test = f["test"].non_empty_string();
    if (s.test.find("{scene}") == std::string::npos) {
        f["test"].fail("a test name pattern with \"{scene}\"");
    }
    s.how = f["how"].non_empty_string();
    if (auto mark = f.optional("mark")) s.mark = mark->non_empty_string();
    return s;
}

Claim read_claim(const Field& f) {
    f.object({"test", "kind", "what", "validates"});
    Claim c;
    c.test = f["test"].non_empty_string();
    c.kind = f["kind"].string();
    if (c.kind != "exact relation" && c.kind != "closed form") {
        f["kind"].fail("\"exact relation\" or \"closed form\"");
    }
    c.what = f["what"].non_empty_string();
    for (const Field& v : f["validates"].array(1)) {
        const std::string id = v.string();
        if (!feature_by_id(id) && !pair_by_id(id)) {
            v.fail("the id of a feature or an interacting pair (scene/scene_features.h)");
        }
        c.validates.push_back(id);
    }
    return c;
}

}  // namespace coverage_registry

using namespace coverage_registry;

TestRegistry read_test_registry(const std::filesystem::path& file) {
    std::string text;
    try {
        text = read_file_bytes(file);
    } catch (const std::exception&) {
        throw SceneError(file.string(), "", "cannot read the test registry");
    }
    const nlohmann::json doc = parse_json_document(text, file.string());
    RegistryFile ctx{file.string()};
    const Field root(doc, "", ctx);
    root.object({"scene_suites", "measured_twin_tests", "claims"});
    TestRegistry r;
    for (const Field& s : root["scene_suites"].array(1)) r.suites.push_back(read_suite(s));
    const Field twins = root["measured_twin_tests"];
    twins.require_object();
    for (const auto& [scene, _] : twins.raw().items()) {
        r.measured_twin_tests[scene] = twins[scene].non_empty_string();
    }
    for (const Field& c : root["claims"].array()) r.claims.push_back(read_claim(c));
    return r;
}

std::set<std::string> ctest_names(const std::filesystem::path& build_dir) {
    ProcessSpec spec;
    spec.argv = {"ctest", "-N", "--test-dir", build_dir.string()};
    const ProcessResult r = run_process(spec);
    if (!r.ok()) throw std::runtime_error("ctest -N: " + r.describe());
    std::set<std::string> names;
    const std::regex line(R"(^\s*Test\s+#\d+: (\S+)\s*$)");
    std::istringstream in(r.stdout_text);
    for (std::string l; std::getline(in, l);) {
        std::smatch m;
        if (std::regex_match(l, m, line)) names.insert(m[1]);
    }
    return names;
}

}  // namespace cc
