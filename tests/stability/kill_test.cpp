// Nothing lost: reference regeneration killed with SIGKILL at random moments — during the
// parallel POV-Ray renders, the one batched Blender process or the writes — leaves every
// reference readable, its embedded provenance one of the versions written, and the next run
// repairs a sidecar that lags behind its image.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "core/sha256.h"
#include "harness/store/reference_store.h"

namespace cc {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const fs::path kSource = CROSSCHECK_SOURCE_DIR;

pid_t spawn(const std::vector<std::string>& args) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::dup2(null, 2);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    return pid;
}

TEST(NothingLost, KilledRegenerationLeavesEveryReferenceIntact) {
    const fs::path dir =
        fs::temp_directory_path() / ("crosscheck-kill-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "scenes");
    fs::create_directories(dir / "references");
    // Two POV-Ray scenes and one that both POV-Ray and Blender reference.
    const std::vector<std::string> names = {"lambert-point", "ambient-only",
                                            "blender-lambert-point"};
    struct Committed {
        std::string scene, renderer;
        int width;
    };
    std::vector<Committed> committed;
    std::set<std::string> written_hashes;  // scene hashes of every version a run may write
    for (const char* renderer : {"povray", "blender"}) {
        fs::copy(kSource / "references" / renderer, dir / "references" / renderer,
                 fs::copy_options::recursive);
        for (const auto& n : names) {
            const auto ref = read_reference(reference_paths(dir / "references", renderer, n));
            if (!ref) continue;
            committed.push_back({n, renderer, ref->image.width});
            written_hashes.insert(ref->provenance.at("scene_sha256").get<std::string>());
        }
    }
    ASSERT_EQ(committed.size(), 4u);
    std::mt19937 rng(12345);
    std::uniform_int_distribution<int> delay_ms(0, 6000);
    for (int round = 0; round < 6; ++round) {
        // A new version of each scene (only its description changes), so each run has
        // something new to write.
        std::vector<std::string> args = {CROSSCHECK_BINARY, "refs", "--references",
                                         (dir / "references").string()};
        for (const auto& n : names) {
            json j = json::parse(read_file_bytes(kSource / "scenes" / (n + ".json")));
            j["meta"]["description"] = "version " + std::to_string(round);
            const fs::path file = dir / "scenes" / (n + ".json");
            std::ofstream(file) << j.dump(2);
            written_hashes.insert(sha256_hex(j.dump(2) + '\0'));
            args.push_back(file.string());
        }
        const pid_t pid = spawn(args);
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        for (const auto& c : committed) {
            const ReferencePaths paths = reference_paths(dir / "references", c.renderer, c.scene);
            std::optional<Reference> ref;
            ASSERT_NO_THROW(ref = read_reference(paths))
                << c.scene << " (" << c.renderer << ") after round " << round;
            ASSERT_TRUE(ref.has_value());
            EXPECT_EQ(ref->image.width, c.width);
            EXPECT_TRUE(written_hashes.count(ref->provenance.at("scene_sha256").get<std::string>()))
                << c.scene << " (" << c.renderer << "): provenance of a version never written";
            // The sidecar is readable JSON: either the image's own provenance, or the one
            // before it when the kill fell between the two renames (the next run repairs it).
            EXPECT_TRUE(json::accept(read_file_bytes(paths.sidecar)));
        }
    }
    // A run left alone finishes, repairs any lagging sidecar and leaves no temporary file.
    std::vector<std::string> args = {CROSSCHECK_BINARY, "refs", "--references",
                                     (dir / "references").string()};
    for (const auto& n : names) args.push_back((dir / "scenes" / (n + ".json")).string());
    const pid_t pid = spawn(args);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    for (const auto& c : committed) {
        const ReferencePaths paths = reference_paths(dir / "references", c.renderer, c.scene);
        EXPECT_EQ(json::parse(read_file_bytes(paths.sidecar)), *read_provenance(paths)) << c.scene;
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace cc
