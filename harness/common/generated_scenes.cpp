#include "harness/common/generated_scenes.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace cc {

Scene make_bench_scene(int triangles, int lights, int width, int height) {
    Scene s;
    s.source = "bench-" + std::to_string(triangles) + "tri-" + std::to_string(lights) + "lights";
    s.meta.description = "generated bench scene";
    s.image = {width, height, 1};
    s.camera = PerspectiveCamera{{0, 2, 6}, {0, 0.8, 0}, {0, 1, 0}, 45};
    s.ambient_light = Rgb{0.1, 0.1, 0.1};
    Material plastic, floor;
    plastic.name = "plastic";
    plastic.ambient = Rgb{0.1, 0.1, 0.1};
    plastic.diffuse = Rgb{0.6, 0.6, 0.7};
    plastic.highlight = Highlight{HighlightModel::kPhong, {0.4, 0.4, 0.4}, 40, false};
    floor.name = "floor";
    floor.ambient = Rgb{0.1, 0.1, 0.1};
    floor.diffuse = Rgb{0.5, 0.5, 0.5};
    s.materials = {plastic, floor};
    for (int i = 0; i < lights; ++i) {
        const double a = 2 * std::numbers::pi * i / lights;
        const double r = 0.5 + 0.5 * std::cos(a), g = 0.5 + 0.5 * std::cos(a + 2.1),
                     b = 0.5 + 0.5 * std::cos(a + 4.2);
        const double scale = 1.5 / lights;
        s.lights.push_back(Light{"light" + std::to_string(i),
                                 {r * scale, g * scale, b * scale},
                                 true,
                                 PointLight{{4 * std::cos(a), 4, 4 * std::sin(a)}, NoFalloff{}}});
    }
    // nu × nv grid: 2·nu·(nv − 1) triangles with nv = nu / 2.
    const int nu = std::max(4, static_cast<int>(std::sqrt(triangles)));
    TriangleMesh mesh = uv_sphere(nu, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
    s.objects.push_back(Object{"sphere", 0, std::move(mesh)});
    s.objects.push_back(Object{"ground", 1, Plane{{0, 1, 0}, 0}});
    return s;
}

Scene make_tessellation_scene(int segments, int width, int height) {
    Scene s;
    s.source = std::string(kTessellationSceneName) + ".json";
    s.meta.description = "generated bench scene: analytic or UV-tessellated sphere";
    s.image = {width, height, 1};
    s.camera = PerspectiveCamera{{0, 1.6, 4.5}, {0, 0.9, 0}, {0, 1, 0}, 40};
    Material plastic, floor;
    plastic.name = "plastic";
    plastic.diffuse = Rgb{0.6, 0.5, 0.4};
    plastic.highlight = Highlight{HighlightModel::kPhong, {0.5, 0.5, 0.5}, 40, false};
    floor.name = "floor";
    floor.diffuse = Rgb{0.5, 0.5, 0.5};
    s.materials = {plastic, floor};
    s.lights.push_back(Light{"key", {1, 1, 1}, true, PointLight{{-3, 4, 3}, NoFalloff{}}});
    const Vec3 center{0, 1, 0};
    if (segments == 0) {
        s.objects.push_back(Object{"sphere", 0, Sphere{center, 1}});
    } else {
        s.objects.push_back(
            Object{"sphere", 0, uv_sphere(segments, center, {1, 0, 0}, {0, 1, 0}, {0, 0, 1})});
    }
    s.objects.push_back(Object{"ground", 1, Plane{{0, 1, 0}, 0}});
    return s;
}

std::vector<StageScene> share_stage_scenes(const Scene& scene) {
    Scene no_lights = scene;
    no_lights.lights.clear();
    Scene no_shadows = scene;
    for (Light& l : no_shadows.lights) l.shadows = false;
    return {{"camera rays alone (its lights removed)", std::move(no_lights)},
            {"its lights, no shadow rays", std::move(no_shadows)}};
}

TriangleMesh uv_sphere(int nu, const Vec3& center, const Vec3& e1, const Vec3& pole,
                       const Vec3& e2) {
    const int nv = std::max(2, nu / 2);
    TriangleMesh mesh;
    for (int j = 0; j <= nv; ++j) {
        const double th = std::numbers::pi * j / nv;
        for (int i = 0; i < nu; ++i) {
            const double ph = 2 * std::numbers::pi * i / nu;
            const Vec3 n = e1 * (std::sin(th) * std::cos(ph)) + pole * std::cos(th) +
                           e2 * (std::sin(th) * std::sin(ph));
            mesh.positions.push_back(center + n);
            mesh.normals.push_back(n);
        }
    }
    auto idx = [&](int i, int j) { return static_cast<std::uint32_t>(j * nu + (i % nu)); };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            if (j != 0) mesh.triangles.push_back({idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)});
            if (j != nv - 1) {
                mesh.triangles.push_back({idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)});
            }
        }
    }
    return mesh;
}

}  // namespace cc
