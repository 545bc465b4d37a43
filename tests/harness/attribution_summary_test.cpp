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

}  // namespace
}  // namespace cc
