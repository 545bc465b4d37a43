#include "harness/common/progress.h"

#include <unistd.h>

#include <cstdio>

namespace cc {

Progress::Progress(int total)
    : total_(total), tty_(::isatty(2) != 0), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
    done();
}

void Progress::step(const std::string& what) {
    const std::lock_guard lock(mutex_);
    ++current_;
    if (!tty_) return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // The time left, from the mean time of the items started before this one.
    std::string left;
    if (current_ > 1 && current_ <= total_) {
        char buf[48];
        std::snprintf(buf, sizeof buf, ", about %.0f s left",
                      s / (current_ - 1) * (total_ - current_ + 1));
        left = buf;
    }
    std::fprintf(stderr, "\r\033[K[%d/%d] %s (%.1f s%s)", current_, total_, what.c_str(), s,
                 left.c_str());
    std::fflush(stderr);
}

void Progress::done() {
    const std::lock_guard lock(mutex_);
    if (tty_ && current_ > 0) {
        std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
    }
}

}  // namespace cc
