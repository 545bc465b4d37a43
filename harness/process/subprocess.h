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
    //
    // The confined child also runs in a PID namespace of its own, under a small init process of
    // crosscheck's: when the command exits, is killed or times out, every process it started
    // ends with it, one that called setsid(2) included. It runs without capabilities
    // (no_new_privs), so it cannot undo any of its mounts.
    std::optional<std::filesystem::path> writable_only_under;
    // With writable_only_under: folders the child sees empty (an empty read-only tmpfs over
    // each), so that it cannot read them, except for the paths in `visible`.
    std::vector<std::filesystem::path> hidden;
    // Files or folders inside a hidden folder that stay visible at their path, read-only (a
    // program the command runs). writable_only_under is always visible, and writable.
    std::vector<std::filesystem::path> visible;
    // When set, called with each complete line of the child's stdout as it arrives (for a
    // renderer's progress); stdout_text keeps the whole output, or its tail.
    std::function<void(const std::string&)> on_stdout_line;
    // When non-zero, stdout_text and stderr_text keep only their last `output_tail_bytes` bytes
    // each, so that a program that floods its output cannot exhaust crosscheck's memory
    // (on_stdout_line still sees every line, cut at that length). 0 keeps all of it.
    std::size_t output_tail_bytes = 0;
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
    // Bytes dropped from the front of each by ProcessSpec::output_tail_bytes.
    std::size_t stdout_dropped = 0;
    std::size_t stderr_dropped = 0;
    double seconds = 0;

    bool ok() const { return outcome == Outcome::kExited && exit_code == 0; }
    // "exited with status 3", "killed by signal 11 (Segmentation fault)", "timed out after 5 s",
    // "not found on PATH", followed by the last lines of stderr.
    std::string describe() const;
    // describe() in two parts: the outcome alone, and "; stderr:\n" with stderr's last 2000
    // characters (empty when stderr is).
    std::string outcome_text() const;
    std::string stderr_tail() const;
};

ProcessResult run_process(const ProcessSpec& spec);

// The full path of an executable found on PATH (or the given path if it contains '/').
std::optional<std::filesystem::path> find_executable(const std::string& name);

// argv joined with shell quoting, for provenance records and messages.
std::string shell_quote(const std::vector<std::string>& argv);

}  // namespace cc
