#include "harness/subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <poll.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace cc {

std::optional<std::filesystem::path> find_executable(const std::string& name) {
    auto executable = [](const std::filesystem::path& p) {
        struct stat st {};
        return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
    };
    if (name.find('/') != std::string::npos) {
        // Absolute, so that it still names the same file after the child changes directory.
        if (executable(name)) return std::filesystem::absolute(name);
        return std::nullopt;
    }
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty()) continue;
        const auto candidate = std::filesystem::path(dir) / name;
        if (executable(candidate)) return candidate;
    }
    return std::nullopt;
}

std::string shell_quote(const std::vector<std::string>& argv) {
    std::string out;
    for (const auto& a : argv) {
        if (!out.empty()) out += ' ';
        const bool plain = !a.empty() && a.find_first_not_of(
                                             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                             "0123456789+-_=./:,%@") == std::string::npos;
        if (plain) {
            out += a;
            continue;
        }
        out += '\'';
        for (char c : a) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
        out += '\'';
    }
    return out;
}

std::string ProcessResult::describe() const {
    std::string s;
    switch (outcome) {
        case Outcome::kExited:
            s = "exited with status " + std::to_string(exit_code);
            break;
        case Outcome::kSignalled:
            s = "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
            break;
        case Outcome::kTimedOut:
            s = "timed out after " + std::to_string(static_cast<long>(seconds)) +
                " s and was killed";
            break;
        case Outcome::kNotFound:
            return "not found (is it installed? tools/install-deps.sh installs it)";
    }
    // The tail of stderr is where renderers say what went wrong.
    std::string tail = stderr_text;
    constexpr std::size_t kTail = 2000;
    if (tail.size() > kTail) tail = "..." + tail.substr(tail.size() - kTail);
    if (!tail.empty()) s += "; stderr:\n" + tail;
    return s;
}

namespace {

void drain(int fd, std::string& into) {
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
            into.append(buf, static_cast<std::size_t>(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        return;  // 0: end of file; EAGAIN: nothing more for now
    }
}

}  // namespace

ProcessResult run_process(const ProcessSpec& spec) {
    ProcessResult result;
    if (spec.argv.empty()) throw std::invalid_argument("run_process: empty argv");
    const auto exe = find_executable(spec.argv[0]);
    if (!exe) {
        result.outcome = ProcessResult::Outcome::kNotFound;
        return result;
    }
    int out_pipe[2], err_pipe[2];
    if (::pipe2(out_pipe, O_CLOEXEC) != 0 || ::pipe2(err_pipe, O_CLOEXEC) != 0) {
        throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    }
    std::vector<std::string> env_strings;
    for (char** e = environ; *e; ++e) {
        const std::string kv = *e;
        const auto eq = kv.find('=');
        if (eq != std::string::npos && spec.env.count(kv.substr(0, eq))) continue;
        env_strings.push_back(kv);
    }
    for (const auto& [k, v] : spec.env) env_strings.push_back(k + "=" + v);
    std::vector<char*> envp, argv;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> args = spec.argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);

    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        ::setpgid(0, 0);  // its own group, so a timeout kills the renderer's children too
        ::dup2(out_pipe[1], 1);
        ::dup2(err_pipe[1], 2);
        const int devnull = ::open("/dev/null", O_RDONLY);
        if (devnull >= 0) ::dup2(devnull, 0);
        if (!spec.working_directory.empty() && ::chdir(spec.working_directory.c_str()) != 0) {
            ::_exit(127);
        }
        ::execve(exe->c_str(), argv.data(), envp.data());
        const char msg[] = "crosscheck: exec failed\n";
        [[maybe_unused]] const auto n = ::write(2, msg, sizeof msg - 1);
        ::_exit(127);
    }
    ::setpgid(pid, pid);
    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    ::fcntl(out_pipe[0], F_SETFL, O_NONBLOCK);
    ::fcntl(err_pipe[0], F_SETFL, O_NONBLOCK);

    const auto deadline = start + spec.timeout;
    bool timed_out = false;
    int status = 0;
    for (;;) {
        const pid_t w = ::waitpid(pid, &status, WNOHANG);
        drain(out_pipe[0], result.stdout_text);
        drain(err_pipe[0], result.stderr_text);
        if (w == pid) break;
        if (std::chrono::steady_clock::now() >= deadline) {
            ::kill(-pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            timed_out = true;
            break;
        }
        pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
        ::poll(fds, 2, 20);
    }
    drain(out_pipe[0], result.stdout_text);
    drain(err_pipe[0], result.stderr_text);
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (timed_out) {
        result.outcome = ProcessResult::Outcome::kTimedOut;
    } else if (WIFSIGNALED(status)) {
        result.outcome = ProcessResult::Outcome::kSignalled;
        result.signal = WTERMSIG(status);
    } else {
        result.exit_code = WEXITSTATUS(status);
    }
    return result;
}

}  // namespace cc
