// excuse_explained (harness/compare/explained.h): a failing pixel is excused only when the whole
// difference beyond the threshold lies in the bound's direction and within it.
#include "harness/compare/explained.h"

#include <gtest/gtest.h>

namespace cc {
namespace {

constexpr double kFail = 1e-3;

// One pixel: engine 0.5, the reference `reference` in channel 0, the bound `bound` there.
Explained excuse_one(double reference, double bound, Image* excused = nullptr,
                     bool two_sided = false) {
    Image engine(1, 1), ref(1, 1), b(1, 1);
    engine.set(0, 0, {0.5, 0.5, 0.5});
    ref.set(0, 0, {reference, 0.5, 0.5});
    b.set(0, 0, {bound, 0, 0});
    Explained e;
    const Image out = excuse_explained(engine, ref, {b, two_sided, "test bound"}, kFail, e);
    if (excused) *excused = out;
    return e;
}

TEST(ExcuseExplained, ADarkerReferenceWithinTheBoundIsExplained) {
    Image excused;
    const Explained e = excuse_one(0.45, 0.05, &excused);
    EXPECT_EQ(e.pixels, 1);
    EXPECT_NEAR(e.max_error, 0.05, 1e-6);
    EXPECT_EQ(excused.at(0, 0).r, 0.5f);  // judged no further: the engine's value
}

TEST(ExcuseExplained, BeyondTheBoundOrBrighterIsNot) {
    EXPECT_EQ(excuse_one(0.44, 0.05).pixels, 0);  // darker by more than bound + threshold
    EXPECT_EQ(excuse_one(0.55, 0.05).pixels, 0);  // the cache only darkens: brighter is unexplained
    EXPECT_EQ(excuse_one(0.498, 0.0).pixels, 0);  // no bound there
    EXPECT_EQ(excuse_one(0.4995, 0.0).pixels, 0);  // within the threshold: not a failing pixel
}

TEST(ExcuseExplained, ATwoSidedBoundExplainsEitherDirectionWithinIt) {
    Image excused;
    Explained e = excuse_one(0.55, 0.05, &excused, true);
    EXPECT_EQ(e.pixels, 1);
    EXPECT_EQ(e.by, "test bound");
    EXPECT_EQ(excused.at(0, 0).r, 0.5f);
    EXPECT_EQ(excuse_one(0.45, 0.05, nullptr, true).pixels, 1);
    EXPECT_EQ(excuse_one(0.552, 0.05, nullptr, true).pixels, 0);  // beyond bound + threshold
    EXPECT_EQ(excuse_one(0.448, 0.05, nullptr, true).pixels, 0);
}

TEST(ExcuseExplained, EveryChannelMustBeExplained) {
    Image engine(1, 1), ref(1, 1), b(1, 1);
    engine.set(0, 0, {0.5, 0.5, 0.5});
    ref.set(0, 0, {0.45, 0.45, 0.45});
    b.set(0, 0, {0.05, 0.05, 0.0});  // blue differs by 0.05 with no bound
    Explained e;
    excuse_explained(engine, ref, {b, false, "test bound"}, kFail, e);
    EXPECT_EQ(e.pixels, 0);
}

TEST(ExcuseExplained, ImagesOfDifferentSizesAreAnError) {
    Explained e;
    EXPECT_THROW(excuse_explained(Image(2, 1), Image(2, 1), {Image(1, 1), false, "b"}, kFail, e),
                 std::invalid_argument);
}

}  // namespace
}  // namespace cc
