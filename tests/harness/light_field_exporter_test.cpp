// The exporters and the light field (docs/povray-mapping.md, docs/blender-mapping.md): POV-Ray
// refuses it; Blender writes a table that is constant over direction in each position cell as
// one AREA lamp per emitting cell, of the cell's radiance, and refuses a table that varies with
// direction.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "exporters/blender/blender_exporter.h"
#include "exporters/povray/povray_exporter.h"
#include "scene/scene_loader.h"
#include "tests/engine/light_field_scene.h"

namespace cc {
namespace {

using json = nlohmann::json;

// A 2 × 2 light field above a sphere; `ntheta` direction cells, entry k of each position cell
// scaled by 1 + k·step (step 0: constant over direction). Cell 2 is black.
json scene(int ntheta, double step) {
    json radiance = json::array();
    const double T[4][3] = {{1, 0.5, 0.25}, {2, 2, 2}, {0, 0, 0}, {0.1, 0.2, 0.3}};
    for (int c = 0; c < 4; ++c) {
        for (int k = 0; k < ntheta; ++k) {
            const double f = 1 + k * step;
            radiance.push_back({T[c][0] * f, T[c][1] * f, T[c][2] * f});
        }
    }
    return light_field_scene({4, 2, 1}, 2, 2, ntheta, 1, radiance);
}

Scene load(const json& j) {
    return parse_scene(j.dump(), "/nonexistent/light_field_exporter_test.json");
}

template <typename Export>
std::string refusal(const json& j, Export e) {
    try {
        e(load(j));
    } catch (const UnsupportedFeature& error) {
        return error.what();
    }
    ADD_FAILURE() << "the export was not refused";
    return {};
}

TEST(LightFieldExport, PovrayRefuses) {
    const std::string why = refusal(scene(1, 0), [](const Scene& s) { export_povray(s); });
    EXPECT_NE(why.find("light 'panel': a light field"), std::string::npos) << why;
}

TEST(LightFieldExport, BlenderRefusesRadianceVaryingWithDirection) {
    const std::string why = refusal(scene(3, 0.01), [](const Scene& s) { export_blender(s); });
    EXPECT_NE(why.find("light 'panel': a light field whose radiance varies with direction"),
              std::string::npos)
        << why;
    EXPECT_TRUE(varies_with_direction(
        std::get<LightFieldLight>(load(scene(3, 0.01)).lights[0].kind).table));
    EXPECT_FALSE(
        varies_with_direction(std::get<LightFieldLight>(load(scene(3, 0)).lights[0].kind).table));
}

TEST(LightFieldExport, BlenderRefusesItWithMirrors) {
    // The loader refuses the pair (no reference renderer makes it), so the exporter's own refusal
    // is reached with the mirror added to the Scene past the loader.
    Scene s = load(scene(1, 0));
    Material chrome;
    chrome.name = "chrome";
    chrome.mirror = Rgb{0.9, 0.9, 0.9};
    s.materials.push_back(chrome);
    Object mirror = s.objects.front();
    mirror.name = "mirror";
    mirror.shape = Sphere{{2, 1, 0}, 0.5};
    mirror.material = static_cast<int>(s.materials.size()) - 1;
    s.objects.push_back(mirror);
    s.max_trace_level = 2;
    std::string why;
    try {
        export_blender(s);
        ADD_FAILURE() << "the export was not refused";
    } catch (const UnsupportedFeature& error) {
        why = error.what();
    }
    EXPECT_NE(why.find("a rect_area or light_field light in a scene with mirrors"),
              std::string::npos)
        << why;
}

// Cell c = b·nu + a is the rectangle of centre C + ((a + ½)/2 − ½)·A1 + ((b + ½)/2 − ½)·A2 and
// sides |A1|/2, |A2|/2 (A_c = A/4); its Cycles radiance P/(4·A_c)·colour is the engine's
// π·(I ⊙ T_c)/A. The black cell 2 has no lamp.
TEST(LightFieldExport, BlenderWritesOneAreaLampPerEmittingCell) {
    const Scene s = load(scene(3, 0));
    EXPECT_EQ(blender_lamps(s.lights[0]), 3u);
    const json lamps = export_blender(s)["lights"];
    ASSERT_EQ(lamps.size(), 3u);
    const double T[4][3] = {{1, 0.5, 0.25}, {2, 2, 2}, {0, 0, 0}, {0.1, 0.2, 0.3}};
    const double I[3] = {4, 2, 1}, A = 2 * 1.5, A_c = A / 4;
    const int cells[3] = {0, 1, 3};
    for (int k = 0; k < 3; ++k) {
        const int c = cells[k], a = c % 2, b = c / 2;
        const json& lamp = lamps[k];
        EXPECT_EQ(lamp["type"], "AREA");
        EXPECT_EQ(lamp["name"], "panel cell " + std::to_string(c));
        EXPECT_EQ(lamp["cast_shadow"], true);
        const Vec3 center = Vec3{0.5, 3, 1} + Vec3{2, 0, 0} * ((a + 0.5) / 2 - 0.5) +
                            Vec3{0, 0, 1.5} * ((b + 0.5) / 2 - 0.5);
        const Vec3 p = to_blender(center);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(lamp["position"][i].get<double>(), p[i], 1e-12);
        EXPECT_NEAR(lamp["size"].get<double>(), 0.75, 1e-15);   // |A2|/2 along Blender's X
        EXPECT_NEAR(lamp["size_y"].get<double>(), 1.0, 1e-15);  // |A1|/2
        for (int i = 0; i < 3; ++i) {
            const double cycles =
                lamp["energy"].get<double>() * lamp["color"][i].get<double>() / (4 * A_c);
            EXPECT_NEAR(cycles, std::numbers::pi * I[i] * T[c][i] / A, 1e-12)
                << "cell " << c << " channel " << i;
        }
    }
}

}  // namespace
}  // namespace cc
