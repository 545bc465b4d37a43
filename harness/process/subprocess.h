// Runs a reference renderer as a child process with a timeout, capturing its output, so that a
// renderer that is missing, crashes or hangs is reported as such, with its stderr.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cc {

struct ProcessSpec {
    std::vector<std::string> argv;            // argv[0] is looked up on PATH if it has no '/'
    std::filesystem::path working_directory;  // empty: inherit
    std::map<std::string, std::string> env;   // variables set (or overridden) for the child
    std::chrono::milliseconds timeout{600000};
    // When set, the child can write only inside this folder: it runs in a private mount
    // namespace (inside a user namespace that maps it to root when crosscheck is not root, as
    // bubblewrap does) where every mount is read-only except a bind mount of this folder. If
    // that cannot be set up, the child exits with kConfinementFailed and says why on stderr; it
    // never runs unconfined.
    std::optional<std::filesystem::path> writable_only_under;
    // When set, called with each complete line of the child's stdout as it arrives (for a
    // renderer's progress); the whole output is still returned in stdout_text.
    std::function<void(const std::string&)> on_stdout_line;
};

// The child's exit status when `writable_only_under` could not be set up.
inline constexpr int kConfinementFailed = 125;

struct ProcessResult {
    enum class Outcome { kExited, kSignalled, kTimedOut, kNotFound };
    Outcome outcome = Outcome::kExited;
    int exit_code = 0;  // when kExited
    int signal = 0;     // when kSignalled
    std::string stdout_text;
    std::string stderr_text;
    double seconds = 0;

    bool ok() const { return outcome == Outcome::kExited && exit_code == 0; }
    // "exited with status 3", "killed by signal 11 (Segmentation fault)", "timed out after 5 s",
    // "not found on PATH", followed by the last lines of stderr.
    std::string describe() const;
};

ProcessResult run_process(const ProcessSpec& spec);

// The full path of an executable found on PATH (or the given path if it contains '/').
std::optional<std::filesystem::path> find_executable(const std::string& name);

// argv joined with shell quoting, for provenance records and messages.
std::string shell_quote(const std::vector<std::string>& argv);

}  // namespace cc
