#include "harness/common/stage_clock.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace cc {
namespace {

using Clock = std::chrono::steady_clock;

struct OpenStage {
    const char* name;
    Clock::time_point since;  // when it last started or resumed counting
};

thread_local StageTimes* recording = nullptr;
thread_local std::vector<OpenStage> open_stages;

void credit(const char* stage, Clock::time_point since, Clock::time_point now) {
    const double s = std::chrono::duration<double>(now - since).count();
    for (auto& [name, seconds] : recording->stages) {
        if (name == stage) {
            seconds += s;
            return;
        }
    }
    recording->stages.emplace_back(stage, s);
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", s);
    return buf;
}

}  // namespace

double StageTimes::total() const {
    double t = 0;
    for (const auto& [name, s] : stages) t += s;
    return t;
}

RecordStages::RecordStages(StageTimes& into) : previous_(recording) {
    recording = &into;
}

RecordStages::~RecordStages() {
    recording = previous_;
}

StageClock::StageClock(const char* stage) {
    if (!recording) return;
    const auto now = Clock::now();
    if (!open_stages.empty()) credit(open_stages.back().name, open_stages.back().since, now);
    open_stages.push_back({stage, now});
}

StageClock::~StageClock() {
    if (!recording || open_stages.empty()) return;
    const auto now = Clock::now();
    credit(open_stages.back().name, open_stages.back().since, now);
    open_stages.pop_back();
    if (!open_stages.empty()) open_stages.back().since = now;
}

std::string stage_table(std::vector<StageTimes> items) {
    std::stable_sort(items.begin(), items.end(), [](const StageTimes& a, const StageTimes& b) {
        return a.total() > b.total();
    });
    StageTimes all{"all", {}};
    std::string out;
    for (const StageTimes& item : items) {
        char head[64];
        std::snprintf(head, sizeof head, "%7.2f s  ", item.total());
        out += head + item.item + ":";
        for (const auto& stage : item.stages) {
            const std::string& name = stage.first;
            out += " " + name + " " + seconds_text(stage.second) + ",";
            auto it = std::find_if(all.stages.begin(), all.stages.end(),
                                   [&](const auto& p) { return p.first == name; });
            if (it == all.stages.end()) {
                all.stages.emplace_back(name, stage.second);
            } else {
                it->second += stage.second;
            }
        }
        out.back() = '\n';
    }
    std::stable_sort(all.stages.begin(), all.stages.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    char head[64];
    std::snprintf(head, sizeof head, "%7.2f s  ", all.total());
    out += head + std::string("summed over the items:");
    for (const auto& [name, s] : all.stages) out += " " + name + " " + seconds_text(s) + ",";
    out.back() = '\n';
    return out;
}

}  // namespace cc
