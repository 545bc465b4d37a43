// The report's local-and-global section (harness/report/local_global.h) on the canonical
// suite's global-illumination scenes: local illumination leaves out a share of the energy that
// grows with the bounce count, and the section shows each scene's three images.
#include "harness/report/local_global.h"

#include <gtest/gtest.h>

namespace cc {
namespace {

TEST(LocalGlobal, LocalLeavesOutMoreWithEveryBounce) {
    const std::filesystem::path source = CROSSCHECK_SOURCE_DIR;
    const auto rows = render_local_global(source / "scenes", source / "references");
    // cornell-box-1, -2, -8, env-gi, gi-ashikhmin, gi-glossy, gi-lightfield-box, gi-point-sun-spot,
    // in name order
    ASSERT_EQ(rows.size(), 8u);
    double previous = 0;
    for (const LocalGlobal& r : rows) {
        // The Cornell boxes differ only in their bounce count.
        const bool box = r.scene.rfind("cornell-box-", 0) == 0;
        if (box) {
            EXPECT_GT(r.missing_share, previous) << r.scene;
        }
        EXPECT_GT(r.missing_share, 0) << r.scene;
        EXPECT_LT(r.missing_share, 1) << r.scene;
        if (box) previous = r.missing_share;
        EXPECT_FALSE(r.cycles_png.empty())
            << r.scene << ": its Cycles reference is shown beside it";
    }
    const std::string html = local_global_section_html(rows);
    EXPECT_NE(html.find("<h2 id=\"local-global\">"), std::string::npos);
    EXPECT_NE(html.find("data-scene=\"cornell-box-8\""), std::string::npos);
    EXPECT_NE(html.find("global, 1 bounce<"), std::string::npos);
    EXPECT_NE(html.find("Cycles 3.4<"), std::string::npos);
    EXPECT_EQ(local_global_section_html({}), "");
}

}  // namespace
}  // namespace cc
