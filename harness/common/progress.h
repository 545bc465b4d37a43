// Progress for long work: on a terminal, one updating line
// "[i/n] what (12.3 s, about 40 s left)"; in logs (stderr not a terminal) nothing, so CI output
// stays readable. Safe to call from several threads (parallel reference renders).
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace cc {

class Progress {
  public:
    explicit Progress(int total);
    ~Progress();

    void step(const std::string& what);  // starts item i+1
    void done();                         // clears the line (the count goes on)

  private:
    std::mutex mutex_;
    int total_;
    int current_ = 0;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace cc
