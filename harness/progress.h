// Progress for long work: on a terminal, one updating line "[i/n] what (time so far)"; in logs
// (stderr not a terminal) nothing, so CI output stays readable.
#pragma once

#include <chrono>
#include <string>

namespace cc {

class Progress {
  public:
    explicit Progress(int total);
    ~Progress();

    void step(const std::string& what);  // starts item i+1
    void done();                         // clears the line

  private:
    int total_;
    int current_ = 0;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace cc
