// Where a long job's time goes (report --timings): the wall time of each named stage of one item,
// summed. A StageClock names the stage the calling thread is in while it lives; a nested clock
// pauses the one around it, so each second is counted once, in the innermost stage. Clocks count
// only while a RecordStages on the same thread collects them (elsewhere they cost a check).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace cc {

struct StageTimes {
    std::string item;
    std::vector<std::pair<std::string, double>> stages;  // in the order first entered, seconds
    double total() const;
};

class RecordStages {
  public:
    explicit RecordStages(StageTimes& into);  // the calling thread's stages go to `into`
    ~RecordStages();
    RecordStages(const RecordStages&) = delete;
    RecordStages& operator=(const RecordStages&) = delete;

  private:
    StageTimes* previous_;
};

class StageClock {
  public:
    explicit StageClock(const char* stage);
    ~StageClock();
    StageClock(const StageClock&) = delete;
    StageClock& operator=(const StageClock&) = delete;
};

// One line per item, the slowest first, then the stages summed over all items:
// "  3.41 s  cornell-box-8: seeded runs 2.90, render 0.41, …".
std::string stage_table(std::vector<StageTimes> items);

}  // namespace cc
