#include "harness/stability_charts.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "engine/integrator.h"
#include "engine/sha256.h"
#include "harness/bench_scenes.h"
#include "harness/compare.h"
#include "harness/gnuplot.h"
#include "harness/report_writer.h"
#include "harness/subprocess.h"
#include "harness/work_dir.h"

namespace cc {
namespace {

Light sun(double theta_degrees, bool shadows) {
    const double t = theta_degrees * std::numbers::pi / 180;
    return Light{"sun", {1, 1, 1}, shadows, DirectionalLight{{-std::sin(t), 0, -std::cos(t)}}};
}

Scene base_scene(int size, double view_width) {
    Scene s;
    s.source = "stability";
    s.image = {size, size, 1};
    s.camera = OrthographicCamera{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, view_width};
    return s;
}

Material matte(double rho) {
    Material m;
    m.name = "m";
    m.diffuse = Rgb{rho, rho, rho};
    return m;
}

// Grazing light on a plane: engine diffuse against ρd·max(0, cos θ).
StabilitySeries grazing() {
    StabilitySeries s{"Grazing light (N.L -> 0 from both sides)",
                      "light angle from the normal (deg)",
                      "|engine - rho_d max(0, cos)|",
                      false,
                      false,
                      {},
                      {},
                      0,
                      "",
                      ""};
    for (double theta = 85; theta <= 95.001; theta += 0.5) {
        Scene sc = base_scene(4, 2);
        sc.lights = {sun(theta, true)};
        sc.materials = {matte(0.8)};
        sc.objects = {Object{"wall", 0, Plane{{0, 0, 1}, 0}}};
        const double v = render(sc).pixels[0];
        s.x.push_back(theta);
        s.y.push_back(std::abs(v - 0.8 * std::max(0.0, std::cos(theta * std::numbers::pi / 180))));
    }
    s.verdict = "continuous through 90 deg, never negative (Stability.GrazingLight...)";
    return s;
}

// Phong exponent: the brightest highlight pixel on a sphere. As n grows the highlight shrinks
// below a pixel and disappears from a pixel-centre sampling: the model aliases.
StabilitySeries exponent() {
    StabilitySeries s{"Phong exponent n (highlight peak on a 64x64 sphere)",
                      "exponent n",
                      "brightest highlight pixel",
                      true,
                      false,
                      {},
                      {},
                      0,
                      "",
                      ""};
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
    s.break_label = "highlight narrower than a pixel";
    s.verdict = "finite and within [0, rho_s] for n in 0..1e9 (Stability.ExtremeExponents...)";
    return s;
}

// A point light approaching a surface with inverse-square falloff: the lit pixel grows as 1/d².
StabilitySeries light_distance() {
    StabilitySeries s{"Light approaching a surface (inverse square)",
                      "light distance d",
                      "brightest pixel",
                      true,
                      true,
                      {},
                      {},
                      0,
                      "",
                      ""};
    for (double d : {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
        Scene sc = base_scene(33, 2);
        sc.lights = {Light{"bulb", {1, 1, 1}, true, PointLight{{0, 0, d}, InverseSquareFalloff{}}}};
        sc.materials = {matte(0.5)};
        sc.objects = {Object{"wall", 0, Plane{{0, 0, 1}, 0}}};
        s.x.push_back(d);
        s.y.push_back(max_value(render(sc)));
        if (!s.break_x && s.y.back() > 1e6) s.break_x = d;
    }
    s.break_label = "1/d^2 above 1e6: unbounded as d -> 0";
    s.verdict =
        "finite at every d, including on and inside the surface (Stability.LightOnOrInside...)";
    return s;
}

// Scene scale: the shadow a sphere casts on a plane, counted in plane pixels. The engine keeps
// POV-Ray's absolute 1e-3 shadow tolerance, so a scene much smaller than it loses its shadows
// (and a scene far from the origin widens it: Stability.NoAcne... checks there is no acne).
StabilitySeries scale() {
    StabilitySeries s{"Scene scale (sphere over a plane, sun at 30 deg)",
                      "scale",
                      "shadowed plane pixels",
                      true,
                      false,
                      {},
                      {},
                      0,
                      "",
                      ""};
    for (double k : {1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4, 1e5}) {
        Scene sc = base_scene(48, 6 * k);
        sc.camera = OrthographicCamera{{0, 0, 5 * k}, {0, 0, 0}, {0, 1, 0}, 6 * k};
        sc.lights = {sun(30, true)};
        sc.materials = {matte(0.5)};
        sc.objects = {Object{"ball", 0, Sphere{{0, 0, 2 * k}, k}},
                      Object{"wall", 0, Plane{{0, 0, 1}, 0}}};
        const Image img = render(sc);
        int shadowed = 0;
        for (int y = 0; y < img.height; ++y) {
            for (int x = 0; x < img.width; ++x) {
                const double px = ((x + 0.5) / img.width - 0.5) * 6;
                const double py = (0.5 - (y + 0.5) / img.height) * 6;
                if (px * px + py * py > 1.05 * 1.05 && img.at(x, y).r == 0) ++shadowed;
            }
        }
        s.x.push_back(k);
        s.y.push_back(shadowed);
        if (shadowed == 0 && k < 1) s.break_x = k;
    }
    s.break_label = "shadows lost below the 1e-3 tolerance";
    s.verdict = "no acne at any scale 1e-4..1e5, spheres and meshes (Stability.NoAcne...)";
    return s;
}

// Coarse smooth meshes: the shadow terminator of a tessellated sphere against the analytic one.
StabilitySeries terminator() {
    StabilitySeries s{"Shadow terminator of a smooth tessellated sphere",
                      "segments around",
                      "max |mesh - analytic sphere|",
                      true,
                      true,
                      {},
                      {},
                      0,
                      "",
                      ""};
    Scene ref = base_scene(64, 2.5);
    ref.lights = {sun(60, true)};
    ref.materials = {matte(0.8)};
    ref.objects = {Object{"ball", 0, Sphere{{0, 0, 0}, 1}}};
    const Image exact = render(ref);
    for (int nu : {8, 16, 32, 64, 128, 256}) {
        TriangleMesh mesh = uv_sphere(nu, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0});
        Scene sc = ref;
        sc.objects = {Object{"ball", 0, std::move(mesh)}};
        const Image img = render(sc);
        // Inside the silhouette only (the facets' silhouette differs from the sphere's).
        double err = 0;
        for (int y = 0; y < img.height; ++y) {
            for (int x = 0; x < img.width; ++x) {
                const double px = ((x + 0.5) / 64 - 0.5) * 2.5, py = (0.5 - (y + 0.5) / 64) * 2.5;
                if (px * px + py * py < 0.9 * 0.9)
                    err = std::max(err, std::abs(double(img.at(x, y).r) - exact.at(x, y).r));
            }
        }
        s.x.push_back(nu);
        s.y.push_back(err);
    }
    s.verdict = "smooth normals shade like the sphere, but facets self-shadow near the terminator";
    return s;
}

}  // namespace

std::vector<StabilitySeries> run_stability_series() {
    return {grazing(), exponent(), light_distance(), scale(), terminator()};
}

std::string stability_chart_svg(const StabilitySeries& s) {
    if (!gnuplot_available()) return "<p>gnuplot not found: no chart</p>";
    const WorkDir dir("stability");
    {
        std::ofstream data(dir.path() / "data.dat");
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            data << s.x[i] << " " << (s.log_y ? std::max(s.y[i], 1e-12) : s.y[i]) << "\n";
        }
        std::ofstream plot(dir.path() / "plot.gp");
        plot << "set terminal svg size 460,300 font 'sans,10'\nset output 'chart.svg'\n"
             << (s.log_x ? "set logscale x\n" : "") << (s.log_y ? "set logscale y\n" : "")
             << "set xlabel '" << s.x_label << "' noenhanced\nset ylabel '" << s.y_label
             << "' noenhanced\nset title '" << s.regime << "' noenhanced\nset grid\nunset key\n";
        if (s.break_x != 0) {
            plot << "set arrow from " << s.break_x << ", graph 0 to " << s.break_x
                 << ", graph 1 nohead lc rgb '#d62728' dt 2\nset label '" << s.break_label
                 << "' at " << s.break_x << ", graph 0.92 tc rgb '#d62728' noenhanced\n";
        }
        plot << "plot 'data.dat' with linespoints pt 7 ps 0.6 lc rgb '#1f77b4'\n";
    }
    return run_gnuplot_svg(dir.path());
}

}  // namespace cc
