// The test registry the coverage matrix reads (tests/coverage/registry.json): which folders of
// scenes the tests compare with which renderers and under which CTest names, the tests that
// check each measured twin, and the claims of the tests that validate a feature or pair without
// a reference scene (an exact relation, a closed form). Each name is held to `ctest -N` by the
// CTest coverage.nothing-unvalidated: a claim of a test that does not exist validates nothing.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cc {

// A folder of scenes compared with reference renderers by CTest tests named from `test`, in
// which "{renderer}" and "{scene}" (the file stem) are replaced.
struct SceneSuite {
    std::filesystem::path folder;  // relative to the source tree
    // The renderer every scene is compared with; empty: each scene's meta.references.
    std::string renderer;
    std::string test;  // e.g. "{renderer}.{scene}"
    std::string how;   // how the reference is made, for the matrix
    std::string mark;  // after each of its scenes in the matrix, e.g. "by hand"; may be empty
};

struct Claim {
    std::string test;                    // a CTest name
    std::string kind;                    // "exact relation" or "closed form"
    std::string what;                    // what the test holds, one line
    std::vector<std::string> validates;  // feature and pair ids
};

struct TestRegistry {
    std::vector<SceneSuite> suites;
    std::map<std::string, std::string> measured_twin_tests;  // scene stem → CTest name
    std::vector<Claim> claims;
};

// Reads and checks the registry: every id a feature or pair of scene/scene_features.h, every
// kind one of the two. Throws SceneError (file, JSON pointer, value) on bad input.
TestRegistry read_test_registry(const std::filesystem::path& file);

// The names `ctest -N` lists for the build folder `build_dir` ("  Test  #12: name").
std::set<std::string> ctest_names(const std::filesystem::path& build_dir);

}  // namespace cc
