#include "harness/process/subprocess.h"

#include <fcntl.h>
#include <linux/capability.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <poll.h>
#include <sys/prctl.h>
#include <algorithm>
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

std::string ProcessResult::outcome_text() const {
    switch (outcome) {
        case Outcome::kExited:
            return "exited with status " + std::to_string(exit_code);
        case Outcome::kSignalled:
            return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
        case Outcome::kTimedOut:
            return "timed out after " + std::to_string(static_cast<long>(seconds)) +
                   " s and was killed";
        case Outcome::kNotFound:
            break;
    }
    return "not found (is it installed? tools/install-deps.sh installs it)";
}

std::string ProcessResult::stderr_tail() const {
    // The tail of stderr is where renderers say what went wrong.
    constexpr std::size_t kTail = 2000;
    if (stderr_text.empty()) return "";
    const bool cut = stderr_text.size() > kTail || stderr_dropped > 0;
    return "; stderr:\n" + std::string(cut ? "..." : "") +
           (stderr_text.size() > kTail ? stderr_text.substr(stderr_text.size() - kTail)
                                       : stderr_text);
}

std::string ProcessResult::describe() const {
    if (outcome == Outcome::kNotFound) return outcome_text();
    return outcome_text() + stderr_tail();
}

namespace {

// One output stream of the child: its text (or its tail) and, for stdout, its lines as they come.
class Capture {
  public:
    Capture(std::string& text, std::size_t& dropped, std::size_t tail,
            const std::function<void(const std::string&)>* on_line)
        : text_(text), dropped_(dropped), tail_(tail), on_line_(on_line) {}

    void add(const char* data, std::size_t n) {
        text_.append(data, n);
        // Cut to the tail only once it is twice as long: amortised, each byte moves once.
        if (tail_ != 0 && text_.size() > 2 * tail_) trim();
        if (!on_line_ || !*on_line_) return;
        for (std::size_t i = 0; i < n; ++i) {
            if (data[i] == '\n') {
                (*on_line_)(line_);
                line_.clear();
            } else if (tail_ == 0 || line_.size() < tail_) {
                line_ += data[i];
            }
        }
    }

    void finish() {
        if (tail_ != 0 && text_.size() > tail_) trim();
    }

  private:
    void trim() {
        const std::size_t drop = text_.size() - tail_;
        text_.erase(0, drop);
        dropped_ += drop;
    }

    std::string& text_;
    std::size_t& dropped_;
    std::size_t tail_;
    const std::function<void(const std::string&)>* on_line_;
    std::string line_;  // the incomplete last line
};

// Reads what the pipe holds, at most `limit` bytes, so that a child that writes without pause
// cannot keep the caller from its timeout.
void drain(int fd, Capture& into, std::size_t limit) {
    char buf[65536];
    for (std::size_t read_so_far = 0; read_so_far < limit;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
            into.add(buf, static_cast<std::size_t>(n));
            read_so_far += static_cast<std::size_t>(n);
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

// A path inside a hidden folder that stays visible: bound over its own place in the empty tmpfs.
struct Reveal {
    std::string path;                    // canonical
    std::vector<std::string> make_dirs;  // the folders to make in the tmpfs, outermost first
    bool directory = false;
    bool writable = false;
    unsigned long keep_flags = 0;
};

struct Confinement {
    std::string writable;  // canonical
    std::vector<MountPoint> mounts;
    std::vector<std::string> hidden;  // canonical, none inside another
    std::vector<Reveal> reveals;
    std::vector<int> reveal_fds;  // sized before fork: the child may not allocate
    bool as_root = false;
    std::string uid_map, gid_map;
};

bool inside(const std::filesystem::path& path, const std::filesystem::path& dir) {
    const auto rel = path.lexically_relative(dir);
    return !rel.empty() && *rel.begin() != "..";
}

// "/proc/self/fd/N" into buf, without allocating.
void fd_path(int fd, char (&buf)[32]) {
    const char prefix[] = "/proc/self/fd/";
    std::memcpy(buf, prefix, sizeof prefix - 1);
    char digits[12];
    int n = 0;
    do {
        digits[n++] = static_cast<char>('0' + fd % 10);
        fd /= 10;
    } while (fd > 0);
    std::size_t at = sizeof prefix - 1;
    while (n > 0) buf[at++] = digits[--n];
    buf[at] = '\0';
}

void child_confine(Confinement& c) {
    // Root with CAP_SYS_ADMIN needs only the mount namespace. Anyone else (a user, or root in a
    // container without CAP_SYS_ADMIN) gets it inside a user namespace of its own. The PID
    // namespace holds the processes this one forks from now on.
    const bool mount_namespace_only = c.as_root && ::unshare(CLONE_NEWNS | CLONE_NEWPID) == 0;
    if (!mount_namespace_only) {
        if (::unshare(CLONE_NEWUSER | CLONE_NEWNS | CLONE_NEWPID) != 0) {
            child_fail("unshare(CLONE_NEWUSER | CLONE_NEWNS | CLONE_NEWPID)");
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
    // What stays visible is held open before the folders around it are covered.
    for (std::size_t i = 0; i < c.reveals.size(); ++i) {
        c.reveal_fds[i] = ::open(c.reveals[i].path.c_str(), O_PATH | O_CLOEXEC);
        if (c.reveal_fds[i] < 0) child_fail(c.reveals[i].path.c_str());
    }
    for (const auto& h : c.hidden) {
        if (::mount("tmpfs", h.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, "mode=0755,size=1m") != 0) {
            child_fail(h.c_str());
        }
    }
    for (std::size_t i = 0; i < c.reveals.size(); ++i) {
        const Reveal& r = c.reveals[i];
        for (const auto& d : r.make_dirs) {
            if (::mkdir(d.c_str(), 0755) != 0 && errno != EEXIST) child_fail(d.c_str());
        }
        if (r.directory) {
            if (::mkdir(r.path.c_str(), 0755) != 0 && errno != EEXIST) child_fail(r.path.c_str());
        } else {
            const int fd = ::open(r.path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0644);
            if (fd < 0) child_fail(r.path.c_str());
            ::close(fd);
        }
        char source[32];
        fd_path(c.reveal_fds[i], source);
        if (::mount(source, r.path.c_str(), nullptr, MS_BIND, nullptr) != 0) {
            child_fail(r.path.c_str());
        }
        if (!r.writable) {
            const unsigned long flags = MS_REMOUNT | MS_BIND | MS_RDONLY | r.keep_flags;
            if (::mount(nullptr, r.path.c_str(), nullptr, flags, nullptr) != 0) {
                child_fail(r.path.c_str());
            }
        }
        ::close(c.reveal_fds[i]);
    }
    for (const auto& h : c.hidden) {
        const unsigned long flags = MS_REMOUNT | MS_BIND | MS_RDONLY | MS_NOSUID | MS_NODEV;
        if (::mount(nullptr, h.c_str(), nullptr, flags, nullptr) != 0) child_fail(h.c_str());
    }
}

// The command runs without any capability, and execve cannot give it one (no_new_privs): it
// cannot unmount what covers the hidden folders, remount a file system writable or enter
// another namespace, even as root.
void child_drop_capabilities() {
    if (::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) child_fail("prctl(PR_SET_NO_NEW_PRIVS)");
    for (int cap = 0; cap < 64 && ::prctl(PR_CAPBSET_READ, cap, 0, 0, 0) >= 0; ++cap) {
        ::prctl(PR_CAPBSET_DROP, cap, 0, 0, 0);  // EPERM without CAP_SETPCAP: no_new_privs holds
    }
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct data[2] = {};
    if (::syscall(SYS_capset, &header, data) != 0) child_fail("capset");
}

// In the confined child: its child, pid 1 of the new PID namespace. When that exits, the kernel
// kills every process left in the namespace (pid_namespaces(7)).
pid_t g_init = 0;

void on_terminate(int) {
    // Crosscheck's timeout: the namespace is gone once its init is reaped (run_process).
    if (g_init > 0) ::kill(g_init, SIGKILL);
}

struct Exec {
    const char* exe;
    char* const* argv;
    char* const* envp;
    const char* working_directory;  // empty: inherit
    int status_fd;                  // the command's wait status goes here
};

[[noreturn]] void exec_command(const Exec& e) {
    if (e.working_directory[0] != '\0' && ::chdir(e.working_directory) != 0) ::_exit(127);
    ::execve(e.exe, e.argv, e.envp);
    const char msg[] = "crosscheck: exec failed\n";
    [[maybe_unused]] const auto n = ::write(2, msg, sizeof msg - 1);
    ::_exit(127);
}

[[noreturn]] void run_init(const Exec& e) {
    ::signal(SIGTERM, SIG_DFL);
    sigset_t term;
    sigemptyset(&term);
    sigaddset(&term, SIGTERM);
    ::sigprocmask(SIG_UNBLOCK, &term, nullptr);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    // A /proc of this namespace: the outer one would show every process of the same user, and
    // through /proc/PID/root their view of the file system, hidden folders included. Where a
    // user namespace may not mount one (a container's /proc with masked paths), none.
    if (::mount("proc", "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC, nullptr) != 0 &&
        ::mount("tmpfs", "/proc", "tmpfs", MS_NOSUID | MS_NODEV | MS_NOEXEC, "mode=0555,size=4k") !=
            0) {
        child_fail("mount /proc");
    }
    if (::mount(nullptr, "/proc", nullptr,
                MS_REMOUNT | MS_BIND | MS_RDONLY | MS_NOSUID | MS_NODEV | MS_NOEXEC,
                nullptr) != 0) {
        child_fail("mount -o remount,ro /proc");
    }
    const pid_t command = ::fork();
    if (command < 0) child_fail("fork");
    if (command == 0) {
        child_drop_capabilities();
        exec_command(e);
    }
    int status = 0;
    for (;;) {  // pid 1 reaps every orphan of the namespace; the command's status is kept
        int s = 0;
        const pid_t w = ::waitpid(-1, &s, 0);
        if (w == command) {
            status = s;
            break;
        }
        if (w < 0 && errno != EINTR) child_fail("waitpid");
    }
    if (::write(e.status_fd, &status, sizeof status) != sizeof status) child_fail("status pipe");
    ::_exit(0);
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
    int out_pipe[2], err_pipe[2], status_pipe[2] = {-1, -1};
    const bool confined = spec.writable_only_under.has_value();
    if (::pipe2(out_pipe, O_CLOEXEC) != 0 || ::pipe2(err_pipe, O_CLOEXEC) != 0 ||
        (confined && ::pipe2(status_pipe, O_CLOEXEC) != 0)) {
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
    const std::string exe_path = exe->string();
    const std::string working_directory = spec.working_directory.string();

    // Prepared before fork: the child may not allocate.
    Confinement confinement;
    if (confined) {
        namespace fs = std::filesystem;
        const fs::path writable = fs::canonical(*spec.writable_only_under);
        confinement.writable = writable.string();
        confinement.mounts = read_mount_points();
        confinement.as_root = ::geteuid() == 0;
        confinement.uid_map = "0 " + std::to_string(::geteuid()) + " 1\n";
        confinement.gid_map = "0 " + std::to_string(::getegid()) + " 1\n";
        std::vector<fs::path> hidden;
        for (const auto& h : spec.hidden) {
            std::error_code ec;
            const fs::path p = fs::canonical(h, ec);
            // Never "/", nor the writable folder or a folder inside it: it must stay writable.
            if (ec || !fs::is_directory(p, ec) || p == p.root_path() || inside(p, writable)) {
                continue;
            }
            hidden.push_back(p);
        }
        std::sort(hidden.begin(), hidden.end());
        for (const auto& p : hidden) {
            if (std::none_of(confinement.hidden.begin(), confinement.hidden.end(),
                             [&](const std::string& outer) { return inside(p, outer); })) {
                confinement.hidden.push_back(p.string());
            }
        }
        std::vector<std::pair<fs::path, bool>> shown{{writable, true}};
        for (const auto& v : spec.visible) {
            std::error_code ec;
            const fs::path p = fs::canonical(v, ec);
            if (!ec) shown.emplace_back(p, false);
        }
        std::sort(shown.begin(), shown.end());  // outer paths first
        for (const auto& [path, writable_too] : shown) {
            const fs::path& shown_path = path;  // clang 14 captures no structured binding
            const auto h =
                std::find_if(confinement.hidden.begin(), confinement.hidden.end(),
                             [&](const std::string& d) { return inside(shown_path, d); });
            if (h == confinement.hidden.end()) continue;  // visible as it is
            Reveal r;
            r.path = path.string();
            r.directory = fs::is_directory(path);
            r.writable = writable_too;
            struct statvfs st {};
            if (::statvfs(r.path.c_str(), &st) == 0) {
                if (st.f_flag & ST_NOSUID) r.keep_flags |= MS_NOSUID;
                if (st.f_flag & ST_NODEV) r.keep_flags |= MS_NODEV;
                if (st.f_flag & ST_NOEXEC) r.keep_flags |= MS_NOEXEC;
            }
            fs::path dir = *h;
            const fs::path rel = path.lexically_relative(*h);
            for (auto part = rel.begin(); part != rel.end() && std::next(part) != rel.end();
                 ++part) {
                dir /= *part;
                r.make_dirs.push_back(dir.string());
            }
            confinement.reveals.push_back(std::move(r));
        }
        confinement.reveal_fds.assign(confinement.reveals.size(), -1);
    }
    const Exec exec{exe_path.c_str(), argv.data(), envp.data(), working_directory.c_str(),
                    status_pipe[1]};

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
        if (!confined) exec_command(exec);
        // Crosscheck's SIGTERM (its timeout) waits, blocked, until the init it kills exists.
        ::signal(SIGTERM, on_terminate);
        sigset_t term;
        sigemptyset(&term);
        sigaddset(&term, SIGTERM);
        ::sigprocmask(SIG_BLOCK, &term, nullptr);
        // Confined first: a working directory entered before the bind mount would stay on the
        // read-only mount beneath it.
        child_confine(confinement);
        g_init = ::fork();
        if (g_init < 0) child_fail("fork");
        if (g_init == 0) run_init(exec);
        ::sigprocmask(SIG_UNBLOCK, &term, nullptr);
        int status = 0;
        while (::waitpid(g_init, &status, 0) < 0) {
            if (errno != EINTR) child_fail("waitpid");
        }
        ::_exit(WIFEXITED(status) ? WEXITSTATUS(status) : kConfinementFailed);
    }
    ::setpgid(pid, pid);
    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    if (confined) ::close(status_pipe[1]);
    ::fcntl(out_pipe[0], F_SETFL, O_NONBLOCK);
    ::fcntl(err_pipe[0], F_SETFL, O_NONBLOCK);

    Capture out(result.stdout_text, result.stdout_dropped, spec.output_tail_bytes,
                &spec.on_stdout_line);
    Capture err(result.stderr_text, result.stderr_dropped, spec.output_tail_bytes, nullptr);
    constexpr std::size_t kReadAtOnce = std::size_t{1} << 20;
    const auto deadline = start + spec.timeout;
    bool timed_out = false;
    int status = 0;
    for (;;) {
        const pid_t w = ::waitpid(pid, &status, WNOHANG);
        drain(out_pipe[0], out, kReadAtOnce);
        drain(err_pipe[0], err, kReadAtOnce);
        if (w == pid) break;
        if (std::chrono::steady_clock::now() >= deadline) {
            timed_out = true;
            if (confined) {
                // The child kills its PID namespace's init and exits once that is reaped, so
                // that no process of the command is left when this returns.
                ::kill(pid, SIGTERM);
                const auto grace = std::chrono::steady_clock::now() + std::chrono::seconds(5);
                pid_t reaped = 0;
                while ((reaped = ::waitpid(pid, &status, WNOHANG)) == 0 &&
                       std::chrono::steady_clock::now() < grace) {
                    drain(out_pipe[0], out, kReadAtOnce);
                    drain(err_pipe[0], err, kReadAtOnce);
                    ::usleep(10000);
                }
                if (reaped == pid) break;
            }
            ::kill(-pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            break;
        }
        pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
        ::poll(fds, 2, 20);
    }
    // Bounded: a process left outside a PID namespace (an unconfined child's) may write on.
    drain(out_pipe[0], out, 16 * kReadAtOnce);
    drain(err_pipe[0], err, 16 * kReadAtOnce);
    out.finish();
    err.finish();
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    if (confined) {
        // The command's own status, from the namespace's init; absent when the confinement
        // failed (the child's status 125 says so) or at a timeout.
        int command_status = 0;
        ::fcntl(status_pipe[0], F_SETFL, O_NONBLOCK);
        if (::read(status_pipe[0], &command_status, sizeof command_status) ==
            sizeof command_status) {
            status = command_status;
        }
        ::close(status_pipe[0]);
    }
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
