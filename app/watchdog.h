// `render --timeout S`: a thread that ends the process with exit status 1 when the work it guards
// outlives S seconds. The guard is dropped before any output is written, so a timed-out render
// leaves nothing behind (docs/bad-input.md, "Cost bound and timeout").
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include <unistd.h>

namespace cc::app {

class Watchdog {
  public:
    // No thread when `seconds` is 0: no limit.
    Watchdog(double seconds, std::string what) : what_(std::move(what)) {
        if (seconds <= 0) return;
        thread_ = std::thread([this, seconds] {
            std::unique_lock lock(mutex_);
            if (cv_.wait_for(lock, std::chrono::duration<double>(seconds),
                             [this] { return done_; }))
                return;
            std::fprintf(stderr,
                         "crosscheck: error: %s timed out after %g s (--timeout); nothing "
                         "was written\n",
                         what_.c_str(), seconds);
            // The render's threads cannot be stopped from here; the process ends at once.
            ::_exit(1);
        });
    }

    // Stops the watch: from here on the guarded work may take as long as it takes.
    void disarm() {
        {
            std::lock_guard lock(mutex_);
            done_ = true;
        }
        cv_.notify_one();
        if (thread_.joinable()) thread_.join();
    }

    ~Watchdog() { disarm(); }
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

  private:
    std::string what_;
    std::mutex mutex_;
    std::condition_variable cv_;
    bool done_ = false;
    std::thread thread_;
};

}  // namespace cc::app
