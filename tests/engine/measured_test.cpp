// Measured isotropic BRDFs (engine/measured.h, scene/merl_table.h): the file's layout and its
// rejections, Rusinkiewicz's coordinates against their inverse, the two lookups at and between
// entries, the table's edges (grazing θ_h and θ_d, φ_d's wrap), unmeasured entries, and the
// tabulation of the engine's lobes (engine/merl_tabulation.h).
#include "engine/measured.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "core/atomic_file.h"
#include "engine/integrator.h"
#include "engine/merl_tabulation.h"
#include "scene/scene_loader.h"
#include "tests/harness/temp_dir.h"

namespace cc {
namespace {

// Entry (i, j, k) of channel c holds a value that names it.
MerlTable index_table() {
    MerlTable t;
    for (std::size_t cell = 0; cell < kMerlCells; ++cell) {
        for (int c = 0; c < 3; ++c) t.stored[3 * cell + c] = double(cell) + 0.25 * c;
    }
    return t;
}

Glossy isotropic(GlossyModel model, double alpha) {
    Glossy g;
    g.model = model;
    g.weight = {1, 1, 1};
    g.alpha_x = g.alpha_y = alpha;
    return g;
}

TEST(MerlTable, BytesRoundTripInMerlsLayout) {
    const MerlTable t = index_table();
    const std::string bytes = merl_table_bytes(t);
    ASSERT_EQ(bytes.size(), 34992012u);  // 12 + 3·90·90·180·8
    std::int32_t dims[3];
    std::memcpy(dims, bytes.data(), sizeof dims);
    EXPECT_EQ(dims[0], 90);
    EXPECT_EQ(dims[1], 90);
    EXPECT_EQ(dims[2], 180);
    // Channel G of cell (1, 2, 3) sits after the whole R channel.
    double g = 0;
    std::memcpy(&g, bytes.data() + 12 + (kMerlCells + merl_cell(1, 2, 3)) * 8, 8);
    EXPECT_EQ(g, double(merl_cell(1, 2, 3)) + 0.25);
    EXPECT_EQ(parse_merl_table(bytes).stored, t.stored);
}

void expect_table_rejected(const std::string& bytes, const std::string& message) {
    try {
        parse_merl_table(bytes);
        FAIL() << "accepted, expected: " << message;
    } catch (const MerlTableError& e) {
        EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
}

TEST(MerlTable, RejectsSizeDimensionsAndNonFiniteEntries) {
    const std::string good = merl_table_bytes(MerlTable{});
    expect_table_rejected(good.substr(0, good.size() - 8), "this file has 34992004");
    expect_table_rejected(good + "x", "this file has 34992013");
    std::string dims = good;
    const std::int32_t d = 181;
    std::memcpy(dims.data() + 8, &d, 4);
    expect_table_rejected(dims, "dimensions 90 90 181, expected 90 90 180");
    std::string nan = good;
    const double q = std::numeric_limits<double>::quiet_NaN();
    std::memcpy(nan.data() + 12 + (2 * kMerlCells + merl_cell(4, 5, 6)) * 8, &q, 8);
    expect_table_rejected(nan, "(channel B, theta_half 4, theta_diff 5, phi_diff 6) is nan");
    std::string inf = good;
    const double i = -std::numeric_limits<double>::infinity();
    std::memcpy(inf.data() + 12, &i, 8);
    expect_table_rejected(inf,
                          "entry 0 (channel R, theta_half 0, theta_diff 0, phi_diff 0) is -inf");
}

// merl_coordinates inverts merl_directions, in any frame: the coordinates are the BRDF's own.
TEST(MerlCoordinates, InvertTheirDirectionsInAnyFrame) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.001, 0.999);
    const Vec3 N = normalize(Vec3{0.3, -0.5, 0.8});
    const TangentFrame f = isotropic_frame(N);
    for (int n = 0; n < 2000; ++n) {
        const MerlCoordinates c{u(rng) * std::numbers::pi / 2, u(rng) * std::numbers::pi / 2,
                                u(rng) * std::numbers::pi};
        const MerlDirections d = merl_directions(c);
        if (!(d.V.z > 0 && d.L.z > 0)) continue;
        const auto world = [&](const Vec3& v) { return f.X * v.x + f.Y * v.y + N * v.z; };
        for (const MerlCoordinates& got :
             {merl_coordinates({0, 0, 1}, d.V, d.L), merl_coordinates(N, world(d.V), world(d.L))}) {
            EXPECT_NEAR(got.theta_half, c.theta_half, 1e-7);
            EXPECT_NEAR(got.theta_diff, c.theta_diff, 1e-7);
            EXPECT_NEAR(got.phi_diff, c.phi_diff, 1e-7);
        }
        // V and L swapped: φ_d + π, folded back to the same φ_d.
        const MerlCoordinates swapped = merl_coordinates({0, 0, 1}, d.L, d.V);
        EXPECT_NEAR(swapped.phi_diff, c.phi_diff, 1e-7);
        EXPECT_NEAR(swapped.theta_diff, c.theta_diff, 1e-7);
    }
}

TEST(MerlIndex, IsMerlsIndexFormulaBeforeTruncation) {
    const MerlIndex x =
        merl_index({std::numbers::pi / 8, std::numbers::pi / 4, std::numbers::pi / 2});
    EXPECT_DOUBLE_EQ(x.u, 45);  // 90·√(1/4)
    EXPECT_DOUBLE_EQ(x.v, 45);
    EXPECT_DOUBLE_EQ(x.w, 90);
    const MerlCoordinates c = merl_angles({30, 60, 120});
    EXPECT_DOUBLE_EQ(c.theta_half, std::numbers::pi / 2 / 9);
    EXPECT_DOUBLE_EQ(c.theta_diff, std::numbers::pi / 3);
    EXPECT_DOUBLE_EQ(c.phi_diff, 2 * std::numbers::pi / 3);
}

double entry(const MerlTable& t, int i, int j, int k, int c) {
    return t.value(merl_cell(i, j, k), c) * kMerlScale[c];
}

TEST(MerlLookup, NearestReadsTheCellsEntryTrilinearInterpolatesItsCorners) {
    const MerlTable t = index_table();
    const Rgb n = merl_lookup(t, MeasuredLookup::kNearest, {10.7, 20.2, 30.9});
    EXPECT_EQ(n.r, entry(t, 10, 20, 30, 0));
    EXPECT_EQ(n.b, entry(t, 10, 20, 30, 2));
    // The index table is linear in (i, j, k): trilinear reads it back exactly inside the table.
    const Rgb l = merl_lookup(t, MeasuredLookup::kTrilinear, {10.5, 20.25, 30.75});
    const double expected = (10.5 * 90 + 20.25) * 180 + 30.75;
    EXPECT_NEAR(l.r, expected * kMerlScale[0], 1e-12 * expected);
    EXPECT_NEAR(l.g, (expected + 0.25) * kMerlScale[1], 1e-12 * expected);
}

// Grazing queries: θ_h and θ_d up to π/2 (u, v up to 90) stay in the last cell, constant past
// the last entry; φ_d up to π wraps to entry 0 (φ_d = π is φ_d = 0).
TEST(MerlLookup, TableEdgesClampInThetaAndWrapInPhi) {
    const MerlTable t = index_table();
    for (const MeasuredLookup lookup : {MeasuredLookup::kNearest, MeasuredLookup::kTrilinear}) {
        const Rgb top = merl_lookup(t, lookup, {90, 90, 0});
        EXPECT_EQ(top.r, entry(t, 89, 89, 0, 0));
        const Rgb past = merl_lookup(t, lookup, {89.5, 89.5, 0});
        EXPECT_EQ(past.r, entry(t, 89, 89, 0, 0));
    }
    const Rgb wrap = merl_lookup(t, MeasuredLookup::kTrilinear, {0, 0, 179.75});
    EXPECT_NEAR(wrap.r, 0.25 * entry(t, 0, 0, 179, 0) + 0.75 * entry(t, 0, 0, 0, 0), 1e-15);
    EXPECT_EQ(merl_lookup(t, MeasuredLookup::kTrilinear, {0, 0, 180}).r, entry(t, 0, 0, 0, 0));
    // Directions: light and view at 89.99° from the normal on either side (θ_h → 0, θ_d → π/2)
    // and both at 89.99° on one side (θ_h → π/2): finite, from the last cells.
    const double e = 1e-4 * std::numbers::pi / 180;
    const Vec3 N{0, 0, 1};
    const Vec3 a{std::cos(e), 0, std::sin(e)}, b{-std::cos(e), 0, std::sin(e)},
        c{std::cos(e), 0.01, std::sin(e)};
    Measured m;
    m.table = std::make_shared<const MerlTable>(t);
    for (const MeasuredLookup lookup : {MeasuredLookup::kNearest, MeasuredLookup::kTrilinear}) {
        m.lookup = lookup;
        const MerlIndex across = merl_index(merl_coordinates(N, a, b));
        EXPECT_GT(across.v, 89.99);
        const MerlIndex along = merl_index(merl_coordinates(N, a, normalize(c)));
        EXPECT_GT(along.u, 89.99);
        for (const Rgb& f : {measured_eval(m, N, a, b), measured_eval(m, N, a, normalize(c))}) {
            EXPECT_TRUE(std::isfinite(f.r) && f.r > 0);
        }
    }
}

TEST(MerlLookup, UnmeasuredEntriesReadAsZero) {
    MerlTable t = index_table();
    t.stored[3 * merl_cell(3, 4, 5) + 1] = -1;
    EXPECT_EQ(count_unmeasured(t), 1u);
    EXPECT_EQ(merl_lookup(t, MeasuredLookup::kNearest, {3.5, 4.5, 5.5}).g, 0);
    EXPECT_EQ(merl_lookup(t, MeasuredLookup::kNearest, {3.5, 4.5, 5.5}).r, entry(t, 3, 4, 5, 0));
    // Trilinear: the unmeasured corner weighs in with 0.
    const Rgb l = merl_lookup(t, MeasuredLookup::kTrilinear, {3, 4, 5});
    EXPECT_EQ(l.g, 0);
    const Rgb mid = merl_lookup(t, MeasuredLookup::kTrilinear, {2.5, 4, 5});
    EXPECT_NEAR(mid.g, 0.5 * entry(t, 2, 4, 5, 1), 1e-12 * mid.g);
}

TEST(MeasuredEval, IsTheLookupTimesCosineAboveTheHorizonOnly) {
    Measured m;
    m.table = std::make_shared<const MerlTable>(index_table());
    m.lookup = MeasuredLookup::kNearest;
    const Vec3 N{0, 0, 1};
    const Vec3 V = normalize(Vec3{0.3, 0.1, 0.9}), L = normalize(Vec3{-0.5, 0.2, 0.7});
    const Rgb f = merl_lookup(*m.table, m.lookup, merl_index(merl_coordinates(N, V, L)));
    const Rgb e = measured_eval(m, N, V, L);
    EXPECT_EQ(e.r, f.r * L.z);
    EXPECT_EQ(e.b, f.b * L.z);
    EXPECT_TRUE(measured_eval(m, N, V, Vec3{0, 0.6, -0.8}).is_black());
    EXPECT_TRUE(measured_eval(m, N, Vec3{0, 0.6, -0.8}, L).is_black());
}

// Each entry holds the lobe at its own coordinates, in every channel through its scale.
TEST(Tabulation, EntriesAreTheLobeAtTheirCoordinates) {
    for (const GlossyModel model :
         {GlossyModel::kGgx, GlossyModel::kBeckmann, GlossyModel::kWard}) {
        const Glossy g = isotropic(model, 0.2);
        const MerlTable t = tabulate(g);
        for (const auto& [i, j, k] : {std::array{0, 0, 0}, std::array{12, 30, 45},
                                      std::array{50, 10, 179}, std::array{89, 89, 90}}) {
            const MerlDirections d =
                merl_directions(merl_angles({double(i), double(j), double(k)}));
            const double f = isotropic_brdf(g, d.V, d.L);
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(entry(t, i, j, k, c), f, 1e-15 * f) << i << " " << j << " " << k;
            }
            // The lookup at the entry's directions reads the entry back.
            Measured m{{}, std::make_shared<const MerlTable>(t), MeasuredLookup::kTrilinear, {}};
            if (d.V.z > 0 && d.L.z > 0) {
                EXPECT_NEAR(measured_eval(m, {0, 0, 1}, d.V, d.L).g / d.L.z, f, 1e-6 * f + 1e-12);
            }
        }
    }
    Glossy aniso = isotropic(GlossyModel::kGgx, 0.2);
    aniso.alpha_y = 0.3;
    EXPECT_THROW(tabulate(aniso), std::invalid_argument);
}

// The bound of a lobe tabulated exactly is zero where the lobe is constant, and covers the
// lookup's error at points of the cell off its sub-grid (sampled: the figure is printed).
TEST(Tabulation, BoundCoversTheLookupsErrorInsideCells) {
    const Glossy g = isotropic(GlossyModel::kGgx, 0.1225);
    const MerlTable t = tabulate(g);
    for (const MeasuredLookup lookup : {MeasuredLookup::kNearest, MeasuredLookup::kTrilinear}) {
        const MerlTable b = tabulation_bound(g, t, lookup, 2);
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> u(0, 1);
        double worst = 0;
        for (int n = 0; n < 200000; ++n) {
            const MerlIndex x{u(rng) * 40, u(rng) * 89, u(rng) * 179};
            const MerlDirections d = merl_directions(merl_angles(x));
            if (!(d.V.z > 0 && d.L.z > 0)) continue;
            const double exact = isotropic_brdf(g, d.V, d.L);
            const double err = std::abs(merl_lookup(t, lookup, x).r - exact);
            const double bound = merl_lookup(b, MeasuredLookup::kNearest, x).r;
            worst = std::max(worst, err / std::max(bound, 1e-300));
        }
        std::printf("%s lookup, GGX alpha 0.1225: largest error/bound at 2e5 random points %.3f\n",
                    lookup == MeasuredLookup::kNearest ? "nearest" : "trilinear", worst);
        EXPECT_LE(worst, 1.0);  // sampled: the figure printed is the margin measured
    }
}

}  // namespace
}  // namespace cc
