// Stability charts of the lighting models: grazing light, extreme exponents, Blinn–Phong with
// L = −V, a light approaching a surface, a zero-width spot edge and a zero-size area light.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/integrator.h"
#include "engine/shading.h"
#include "harness/compare/compare.h"
#include "harness/stability/series.h"

namespace cc::stability {

// Grazing light on a plane: engine diffuse against ρd·max(0, cos θ).
StabilitySeries grazing() {
    StabilitySeries s =
        series("Grazing light (N.L -> 0 from both sides)", "light angle from the normal (deg)",
               "|engine - rho_d max(0, cos)|", false, false, "",
               "continuous through 90 deg, never negative (Stability.GrazingLight...)");
    for (double theta = 85; theta <= 95.001; theta += 0.5) {
        Scene sc = base_scene(4, 2);
        sc.lights = {sun(theta, true)};
        sc.materials = {matte(0.8)};
        sc.objects = {Object{"wall", 0, Plane{{0, 0, 1}, 0}}};
        const double v = render(sc).pixels[0];
        s.x.push_back(theta);
        s.y.push_back(std::abs(v - 0.8 * std::max(0.0, std::cos(theta * std::numbers::pi / 180))));
    }
    return s;
}

// Phong exponent: the brightest highlight pixel on a sphere. As n grows the highlight shrinks
// below a pixel and disappears from a pixel-centre sampling: the model aliases.
StabilitySeries exponent() {
    StabilitySeries s =
        series("Phong exponent n (highlight peak on a 64x64 sphere)", "exponent n",
               "brightest highlight pixel", true, false, "highlight narrower than a pixel",
               "finite and within [0, rho_s] for n in 0..1e9 (Stability.ExtremeExponents...)");
    for (double n : {1e-3, 1e-2, 0.1, 1.0, 10.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9}) {
        Scene sc = base_scene(64, 2.5);
        sc.lights = {sun(20, false)};
        Material m;
        m.name = "m";
        m.highlight = Highlight{HighlightModel::kPhong, {1, 1, 1}, n, false};
        sc.materials = {m};
        sc.objects = {Object{"ball", 0, Sphere{{0, 0, 0}, 1}}};
        s.x.push_back(n);
        s.y.push_back(max_value(render(sc)));
        if (!s.break_x && s.y.back() < 0.5) s.break_x = n;
    }
    return s;
}

// Blinn–Phong as L → −V. V = +z, L tilted by ε from −V towards +x, N = H = normalize(L + V)
// (tilted ε/2 from +x towards +z: the point of the highlight's peak, N·L = sin(ε/2) > 0). The
// factor is 1 for every ε > 0; at ε = 0, H is undefined and the engine returns 0. Phong's
// ⟨R·V⟩ⁿ has R = L there for every ε and stays 1: only the halfway vector breaks.
StabilitySeries blinn_opposite() {
    constexpr double kZero = 1e-10;  // where ε = 0 is drawn on the log axis
    StabilitySeries s = series(
        "Blinn-Phong as L -> -V (highlight factor at N = H, n = 20)",
        "angle between L and -V (rad; 0 drawn at 1e-10)", "highlight factor", true, false,
        "L = -V: H undefined, highlight 0",
        "finite, in [0, rho_s]; at L = -V exactly no NaN, and the front-side test (N.L >= 1e-10) "
        "removes the light in a render (Stability.BlinnWithLightOppositeTheViewIsFinite)");
    s.key = "Blinn-Phong <N.H>^n";
    s.key2 = "Phong <R.V>^n";
    const Vec3 D{0, 0, -1};
    for (double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 0.0}) {
        const Vec3 L{std::sin(eps), 0, -std::cos(eps)};
        const Vec3 N{std::cos(eps / 2), 0, std::sin(eps / 2)};
        s.x.push_back(eps > 0 ? eps : kZero);
        s.y.push_back(
            highlight_factor({HighlightModel::kBlinnPhong, {1, 1, 1}, 20, false}, N, D, L));
        s.y2.push_back(highlight_factor({HighlightModel::kPhong, {1, 1, 1}, 20, false}, N, D, L));
    }
    s.break_x = kZero;
    return s;
}

// A point light approaching a surface with inverse-square falloff: the lit pixel grows as 1/d².
StabilitySeries light_distance() {
    StabilitySeries s = series(
        "Light approaching a surface (inverse square)", "light distance d", "brightest pixel", true,
        true, "1/d^2 above 1e6: unbounded as d -> 0",
        "finite at every d, including on and inside the surface (Stability.LightOnOrInside...)");
    for (double d : {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
        Scene sc = base_scene(33, 2);
        sc.lights = {Light{"bulb", {1, 1, 1}, true, PointLight{{0, 0, d}, InverseSquareFalloff{}}}};
        sc.materials = {matte(0.5)};
        sc.objects = {Object{"wall", 0, Plane{{0, 0, 1}, 0}}};
        s.x.push_back(d);
        s.y.push_back(max_value(render(sc)));
        if (!s.break_x && s.y.back() > 1e6) s.break_x = d;
    }
    return s;
}

// A POV-Ray spot (radius 6°) on a wall as its falloff angle closes onto the radius: the width w
// of the smoothstep band goes to 0 and the cone edge becomes a step. Measured: the largest jump
// between neighbouring pixels of one row across the edge, which rises to the full lit value
// ρd·cos 6° ≈ 0.497 once the band is narrower than a pixel (0.09° here), and no further.
StabilitySeries spot_edge() {
    StabilitySeries s = series("Spot edge as falloff -> radius (smoothstep width -> 0)",
                               "falloff - radius (deg)", "largest jump between neighbour pixels",
                               false, false, "radius = falloff: a hard edge",
                               "no division by the zero width: a step, within [0, rho_d] "
                               "(Stability.SpotWithRadiusEqualToFalloffIsAStep)");
    for (double w : {2.0, 1.5, 1.0, 0.75, 0.5, 0.25, 0.1, 0.01, 0.0}) {
        Scene sc = base_scene(256, 2);
        sc.image.height = 1;
        const PovraySpotProfile profile{6, 6 + w, 0};
        sc.lights = {Light{"spot", {1, 1, 1}, true, SpotLight{{0, 0, 5}, {0, 0, 0}, {}, profile}}};
        sc.materials = {matte(0.5)};
        sc.objects = {Object{"wall", 0, Plane{{0, 0, 1}, 0}}};
        const Image img = render(sc);
        double jump = 0;
        for (int x = 1; x < img.width; ++x) {
            jump = std::max(jump, std::abs(double(img.at(x, 0).r) - img.at(x - 1, 0).r));
        }
        s.x.push_back(w);
        s.y.push_back(jump);
    }
    s.break_x = 0;
    return s;
}

// A 5×5 grid area light shrinking to a point: the relative difference of the image sums from
// the point light at its centre. The area light only softens shadows (POV-Ray: the shading
// uses the centre), so the difference is the penumbra's, which narrows as the size s; at s = 0
// every sample sits on the centre.
StabilitySeries area_size() {
    constexpr double kZero = 1e-8;  // where s = 0 is drawn on the log axis
    StabilitySeries s =
        series("Area light shrinking to a point (5x5 grid, sphere on a plane)",
               "light size (0 drawn at 1e-8)", "relative image-sum difference (0 drawn at 1e-12)",
               true, true, "size 0: exactly the point light",
               "a zero-size area light equals the point light at its centre, bit for bit "
               "(Stability.ZeroSizeAreaLightEqualsAPointLight)");
    Scene sc = base_scene(96, 3);
    sc.materials = {matte(0.5)};
    sc.objects = {Object{"ball", 0, Sphere{{0, 0, 1}, 1}}, Object{"wall", 0, Plane{{0, 0, 1}, 0}}};
    const Vec3 c{2, 2, 4};
    auto sum = [&] {
        double total = 0;
        for (float v : render(sc).pixels) total += v;
        return total;
    };
    sc.lights = {Light{"panel", {1, 1, 1}, true, PointLight{c, NoFalloff{}}}};
    const double point = sum();
    for (double size : {1.0, 0.3, 0.1, 0.03, 0.01, 1e-3, 1e-4, 1e-6, 0.0}) {
        sc.lights = {Light{"panel",
                           {1, 1, 1},
                           true,
                           GridAreaLight{c, {size, 0, 0}, {0, size, 0}, 5, 5, NoFalloff{}}}};
        s.x.push_back(size > 0 ? size : kZero);
        s.y.push_back(std::abs(sum() - point) / point);
    }
    s.break_x = kZero;
    return s;
}

}  // namespace cc::stability
