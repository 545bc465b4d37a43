// The attribution's one line (harness/attribution/attribution.h): a term of a light, or, for a
// term that belongs to no light, the term alone.
#include <gtest/gtest.h>

#include "harness/attribution/attribution.h"

namespace cc {
namespace {

TEST(AttributionSummary, ATermOfALight) {
    Attribution a;
    a.by_term = {{"diffuse", 0.9, 0.1}, {"highlight", 0.1, 0.01}};
    a.by_light = {{"light 'key'", 1.0, 0.1}};
    EXPECT_EQ(a.summary(), "diffuse of light 'key' (90% of the difference by term, 100% by light)");
}

TEST(AttributionSummary, TheMirrorBelongsToNoLight) {
    Attribution a;
    a.by_term = {{"mirror", 0.8, 0.1}, {"diffuse", 0.2, 0.01}};
    a.by_light = {{"light 'key'", 1.0, 0.1}};
    EXPECT_EQ(a.summary(), "mirror (80% of the difference by term)");
    EXPECT_TRUE(belongs_to_no_light("mirror"));
    EXPECT_FALSE(belongs_to_no_light("diffuse"));
}

TEST(AttributionSummary, TransmissionBelongsToNoLight) {
    Attribution a;
    a.by_term = {{"transmission", 0.7, 0.1}, {"diffuse", 0.3, 0.01}};
    a.by_light = {{"light 'key'", 1.0, 0.1}};
    EXPECT_EQ(a.summary(), "transmission (70% of the difference by term)");
}

TEST(AttributionSummary, ShadowsThatCarryTheLightsDifferenceAreNamed) {
    Attribution a;
    a.by_term = {{"diffuse", 1.0, 0.1}};
    a.by_light = {{"light 'sun'", 0.9, 0.1}, {"light 'key'", 0.1, 0.01}};
    a.shadows = {{"light 'sun'", 0.95, 0.1}, {"light 'key'", 1.0, 0.01}};
    EXPECT_EQ(a.summary(),
              "shadows of light 'sun' (95% of the light's difference, 90% of the difference by "
              "light)");
    a.shadows[0].share = 0.3;  // the light's own shading carries most of it
    EXPECT_EQ(a.summary(), "diffuse of light 'sun' (100% of the difference by term, 90% by light)");
}

TEST(AttributionSummary, AStatisticalOneGivesTheZScores) {
    Attribution a;
    a.statistical = true;
    a.by_term = {{"diffuse", 1.0, 0.1, 41.3, 2009}};
    a.by_light = {{"light 'panel'", 1.0, 0.1, 41.3, 2009}};
    EXPECT_EQ(a.summary(),
              "diffuse of light 'panel' (z = 41.3, 2009 pixels failing by term; z = 41.3, 2009 by "
              "light: the variants' z-tests)");
}

}  // namespace
}  // namespace cc
