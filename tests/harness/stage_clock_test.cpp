// StageClock (harness/common/stage_clock.h): each second counted once, in the innermost stage;
// nothing counted without a RecordStages on the thread.
#include "harness/common/stage_clock.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace cc::stage_clock_test {
namespace {

void wait_ms(int ms) {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

double seconds_of(const StageTimes& t, const std::string& stage) {
    for (const auto& [name, s] : t.stages) {
        if (name == stage) return s;
    }
    return -1;
}

TEST(StageClock, AnInnerStagePausesTheOuterOne) {
    StageTimes t{"scene", {}};
    const auto t0 = std::chrono::steady_clock::now();
    {
        const RecordStages record(t);
        const StageClock outer("outer");
        wait_ms(20);
        {
            const StageClock inner("inner");
            wait_ms(50);
        }
        wait_ms(20);
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(t.stages.size(), 2u);
    EXPECT_EQ(t.stages[0].first, "outer");  // in the order first entered
    EXPECT_GE(seconds_of(t, "inner"), 0.050);
    EXPECT_GE(seconds_of(t, "outer"), 0.040);
    // Counted once: had the outer stage counted the inner one's 50 ms too, the two would add up
    // to more than the time that passed.
    EXPECT_LE(t.total(), elapsed);
}

TEST(StageClock, AStageEnteredTwiceAddsUp) {
    StageTimes t{"scene", {}};
    {
        const RecordStages record(t);
        for (int i = 0; i < 2; ++i) {
            const StageClock c("render");
            wait_ms(10);
        }
    }
    ASSERT_EQ(t.stages.size(), 1u);
    EXPECT_GE(t.stages[0].second, 0.020);
}

TEST(StageClock, WithoutARecorderNothingIsCounted) {
    StageTimes t{"scene", {}};
    { const StageClock c("render"); }
    { const RecordStages record(t); }
    EXPECT_TRUE(t.stages.empty());
}

TEST(StageClock, TheTableListsTheSlowestItemFirstThenTheSums) {
    const std::string table =
        stage_table({{"fast", {{"render", 0.5}}}, {"slow", {{"render", 1.0}, {"compare", 2.0}}}});
    const auto slow = table.find("slow:"), fast = table.find("fast:");
    ASSERT_NE(slow, std::string::npos);
    ASSERT_NE(fast, std::string::npos);
    EXPECT_LT(slow, fast);
    EXPECT_NE(table.find("summed over the items: compare 2.00, render 1.50"), std::string::npos)
        << table;
}

}  // namespace
}  // namespace cc::stage_clock_test
