// Finds, from outside, a process a confined command started: inside its PID namespace the
// command sees other pids than the test does, so it names the process by a marker in its command
// line instead. The watcher polls /proc for it and, once found, creates `found_file` (which the
// command may wait for, as it can read /tmp).
#pragma once

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

namespace cc::test {

// A process is gone once kill(pid, 0) fails with ESRCH, or it is a zombie waiting to be reaped
// by whoever inherited it.
inline bool process_gone(pid_t pid) {
    if (::kill(pid, 0) != 0 && errno == ESRCH) return true;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) return true;
    const auto close = line.rfind(')');
    return close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'Z';
}

class MarkedProcessWatch {
  public:
    MarkedProcessWatch(std::string marker, std::filesystem::path found_file)
        : marker_(std::move(marker)),
          found_file_(std::move(found_file)),
          thread_([this] { run(); }) {}
    ~MarkedProcessWatch() {
        stop();
        if (pid_ > 0 && !process_gone(pid_)) ::kill(pid_, SIGKILL);  // never left behind
    }
    MarkedProcessWatch(const MarkedProcessWatch&) = delete;
    MarkedProcessWatch& operator=(const MarkedProcessWatch&) = delete;

    // The marked process's pid in the test's namespace, 0 until found. Join first (stop()).
    pid_t pid() const { return pid_; }
    void stop() {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
    }

  private:
    void run() {
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (!stop_ && std::chrono::steady_clock::now() < until) {
            std::error_code ec;
            for (auto it = std::filesystem::directory_iterator("/proc", ec);
                 !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
                const std::filesystem::path& e = it->path();
                const std::string name = e.filename().string();
                if (name.find_first_not_of("0123456789") != std::string::npos) continue;
                std::ifstream in(e / "cmdline");
                const std::string cmdline{std::istreambuf_iterator<char>(in), {}};
                if (cmdline.find(marker_) == std::string::npos) continue;
                pid_ = std::stoi(name);
                std::ofstream(found_file_) << pid_;
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }

    std::string marker_;
    std::filesystem::path found_file_;
    std::atomic<bool> stop_{false};
    std::atomic<pid_t> pid_{0};
    std::thread thread_;
};

// A marker no other process carries: this test process's pid and a counter.
inline std::string unique_marker(const char* what) {
    static int n = 0;
    return std::string("crosscheck-") + what + "-" + std::to_string(::getpid()) + "-" +
           std::to_string(++n);
}

// The marker as one shell word that does not hold it literally ('crossch''eck-…'), so that the
// command line carrying it is not itself the marked process.
inline std::string split_shell_word(const std::string& marker) {
    const std::size_t half = marker.size() / 2;
    return "'" + marker.substr(0, half) + "''" + marker.substr(half) + "'";
}

}  // namespace cc::test
