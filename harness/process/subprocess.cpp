#include "harness/process/subprocess.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <poll.h>
#include <sys/prctl.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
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

// The mount points of this process (field 5 of /proc/self/mountinfo, octal escapes decoded),
// each with the flags a read-only remount must keep: a user namespace may not drop them.
struct MountPoint {
    std::string path;
    unsigned long keep_flags = 0;
};

std::vector<MountPoint> read_mount_points() {
    std::ifstream in("/proc/self/mountinfo");
    if (!in) throw std::runtime_error("cannot read /proc/self/mountinfo");
    std::set<std::string> paths;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string id, parent, dev, root, mount_point;
        fields >> id >> parent >> dev >> root >> mount_point;
        std::string decoded;
        for (std::size_t i = 0; i < mount_point.size(); ++i) {
            if (mount_point[i] == '\\' && i + 3 < mount_point.size()) {
                decoded += static_cast<char>(std::stoi(mount_point.substr(i + 1, 3), nullptr, 8));
                i += 3;
            } else {
                decoded += mount_point[i];
            }
        }
        paths.insert(decoded);
    }
    std::vector<MountPoint> points;
    for (const auto& p : paths) {
        struct statvfs st {};
        if (::statvfs(p.c_str(), &st) != 0) continue;  // hidden under another mount
        unsigned long keep = 0;
        if (st.f_flag & ST_NOSUID) keep |= MS_NOSUID;
        if (st.f_flag & ST_NODEV) keep |= MS_NODEV;
        if (st.f_flag & ST_NOEXEC) keep |= MS_NOEXEC;
        if (st.f_flag & ST_NOATIME) keep |= MS_NOATIME;
        if (st.f_flag & ST_NODIRATIME) keep |= MS_NODIRATIME;
        if (st.f_flag & ST_RELATIME) keep |= MS_RELATIME;
        points.push_back({p, keep});
    }
    return points;
}

// In the forked child, only async-signal-safe calls from here on.
[[noreturn]] void child_fail(const char* step) {
    const char* reason = std::strerror(errno);
    const char prefix[] = "crosscheck: cannot confine the renderer's writes: ";
    [[maybe_unused]] auto n = ::write(2, prefix, sizeof prefix - 1);
    n = ::write(2, step, std::strlen(step));
    n = ::write(2, ": ", 2);
    n = ::write(2, reason, std::strlen(reason));
    n = ::write(2, "\n", 1);
    ::_exit(kConfinementFailed);
}

void child_write(const char* path, const std::string& text) {
    const int fd = ::open(path, O_WRONLY | O_CLOEXEC);
    if (fd < 0 || ::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
        child_fail(path);
    }
    ::close(fd);
}

struct Confinement {
    std::string writable;  // canonical
    std::vector<MountPoint> mounts;
    bool as_root = false;
    std::string uid_map, gid_map;
};

void child_confine(const Confinement& c) {
    // Root with CAP_SYS_ADMIN needs only the mount namespace. Anyone else (a user, or root in a
    // container without CAP_SYS_ADMIN) gets it inside a user namespace of its own.
    const bool mount_namespace_only = c.as_root && ::unshare(CLONE_NEWNS) == 0;
    if (!mount_namespace_only) {
        if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0) {
            child_fail("unshare(CLONE_NEWUSER | CLONE_NEWNS)");
        }
        child_write("/proc/self/setgroups", "deny");
        child_write("/proc/self/uid_map", c.uid_map);
        child_write("/proc/self/gid_map", c.gid_map);
    }
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
        child_fail("mount --make-rprivate /");
    }
    // The writable folder first, as a mount of its own, so that the remounts below skip it.
    if (::mount(c.writable.c_str(), c.writable.c_str(), nullptr, MS_BIND, nullptr) != 0) {
        child_fail(c.writable.c_str());
    }
    for (const auto& m : c.mounts) {
        const unsigned long flags = MS_REMOUNT | MS_BIND | MS_RDONLY | m.keep_flags;
        if (::mount(nullptr, m.path.c_str(), nullptr, flags, nullptr) != 0) {
            child_fail(m.path.c_str());
        }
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

    // Prepared before fork: the child may not allocate.
    Confinement confinement;
    if (spec.writable_only_under) {
        confinement.writable = std::filesystem::canonical(*spec.writable_only_under).string();
        confinement.mounts = read_mount_points();
        confinement.as_root = ::geteuid() == 0;
        confinement.uid_map = "0 " + std::to_string(::geteuid()) + " 1\n";
        confinement.gid_map = "0 " + std::to_string(::getegid()) + " 1\n";
    }

    const pid_t parent = ::getpid();
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        ::setpgid(0, 0);  // its own group, so a timeout kills the renderer's children too
        // The renderer dies with crosscheck (killed, or interrupted at a terminal) instead of
        // rendering on unseen. The forking thread waits for the child, so it outlives it.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);
        ::dup2(out_pipe[1], 1);
        ::dup2(err_pipe[1], 2);
        const int devnull = ::open("/dev/null", O_RDONLY);
        if (devnull >= 0) ::dup2(devnull, 0);
        // Confined first: a working directory entered before the bind mount would stay on the
        // read-only mount beneath it.
        if (spec.writable_only_under) child_confine(confinement);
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
    std::size_t lines_seen = 0;  // stdout_text up to here has been passed to on_stdout_line
    const auto pass_lines = [&] {
        if (!spec.on_stdout_line) return;
        for (auto nl = result.stdout_text.find('\n', lines_seen); nl != std::string::npos;
             nl = result.stdout_text.find('\n', lines_seen)) {
            spec.on_stdout_line(result.stdout_text.substr(lines_seen, nl - lines_seen));
            lines_seen = nl + 1;
        }
    };
    for (;;) {
        const pid_t w = ::waitpid(pid, &status, WNOHANG);
        drain(out_pipe[0], result.stdout_text);
        drain(err_pipe[0], result.stderr_text);
        pass_lines();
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
    pass_lines();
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
