#include "harness/progress.h"

#include <unistd.h>

#include <cstdio>

namespace cc {

Progress::Progress(int total)
    : total_(total), tty_(::isatty(2) != 0), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
    done();
}

void Progress::step(const std::string& what) {
    ++current_;
    if (!tty_) return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r\033[K[%d/%d] %s (%.1f s)", current_, total_, what.c_str(), s);
    std::fflush(stderr);
}

void Progress::done() {
    if (tty_ && current_ > 0) {
        std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
    }
    current_ = 0;
}

}  // namespace cc
