// Stability charts of ray casting and geometry: degenerate triangles, coincident surfaces,
// rays through shared mesh edges (Embree's ROBUST flag on and off), scene scale, the shadow
// terminator of coarse smooth meshes, and mirrors facing each other.
#include <algorithm>
#include <cmath>

#include "engine/integrator.h"
#include "harness/common/generated_scenes.h"
#include "harness/stability/series.h"

namespace cc::stability {
namespace {

int count_pixels(const Image& img, auto&& predicate) {
    int n = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) n += predicate(x, y, img.at(x, y)) ? 1 : 0;
    }
    return n;
}

bool finite(const Rgb& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

// A flat mesh square [−a, a]² at height z, two triangles.
TriangleMesh square(double a, double z) {
    return {{{-a, -a, z}, {a, -a, z}, {a, a, z}, {-a, a, z}}, {{0, 1, 2}, {0, 2, 3}}, {}};
}

}  // namespace

// A sliver triangle whose apex collapses onto its base (height h → 0), with a repeated-vertex
// triangle beside it; the base lies on a row of pixel centres, which keep hitting the sliver
// (edges are inclusive) until its float32 edge cross product underflows (h below FLT_MIN,
// 1.2e-38: Embree flushes denormals). Measured: the pixels the sliver covers and the non-finite
// pixels (a zero-area face has no normal).
StabilitySeries degenerate_triangles() {
    constexpr double kZero = 1e-44;  // where h = 0 is drawn on the log axis
    StabilitySeries s =
        series("Degenerate triangle (apex collapsing onto its base)",
               "apex height h (0 drawn at 1e-44)", "pixels", true, false, "h < FLT_MIN: no hit",
               "finite and within [0, rho_d] with zero-area and repeated-vertex triangles "
               "(Stability.DegenerateTrianglesAndCoincidentSurfacesAreFinite)");
    s.key = "pixels the sliver covers";
    s.key2 = "non-finite pixels";
    for (double h : {1e-1, 3e-2, 1e-2, 1e-3, 1e-4, 1e-6, 1e-9, 1e-12, 1e-20, 1e-30, 1e-40, 0.0}) {
        Scene sc = base_scene(33, 2.5);  // the centre row of pixel centres is y = 0
        sc.lights = {sun(0, true)};
        sc.materials = {matte(0.5)};
        sc.objects = {Object{
            "sliver", 0,
            TriangleMesh{
                {{-1, 0, 0}, {1, 0, 0}, {0, h, 0}, {0.5, -1, 0}}, {{0, 1, 2}, {0, 0, 3}}, {}}}};
        const Image img = render(sc);
        s.x.push_back(h > 0 ? h : kZero);
        s.y.push_back(count_pixels(img, [](int, int, const Rgb& c) { return c.r != 0; }));
        s.y2.push_back(count_pixels(img, [](int, int, const Rgb& c) { return !finite(c); }));
    }
    s.break_x = 1.17549435e-38;  // FLT_MIN
    return s;
}

// Two parallel surfaces a gap g apart, the nearer one bright (ρd 0.8) and listed first, the
// farther dark (0.2), seen head-on from distance 4: the pixels where the farther one shows.
// Embree keeps the nearest hit in float32 (tfar; the planes' double-precision callback accepts
// a later hit within float rounding of it), and mesh vertices are float32, so once g is below
// float's spacing of t at 4 (2^-21 ≈ 4.8e-7) the two are one surface and the later one wins.
StabilitySeries coincident_surfaces() {
    constexpr double kZero = 1e-18;  // where g = 0 is drawn on the log axis
    StabilitySeries s =
        series("Coincident surfaces (near bright, far dark, gap g)", "gap g (0 drawn at 1e-18)",
               "pixels showing the far surface", true, false, "float32 spacing of t at 4",
               "finite and bounded when surfaces coincide; which one shows is then unspecified "
               "(Stability.DegenerateTrianglesAndCoincidentSurfacesAreFinite)");
    s.key = "meshes (float32 vertices)";
    s.key2 = "planes (double)";
    for (double g :
         {1e-2, 1e-4, 1e-6, 7e-7, 5e-7, 3e-7, 2e-7, 1e-7, 1e-8, 1e-10, 1e-12, 1e-14, 0.0}) {
        Scene sc = base_scene(32, 2);
        sc.lights = {sun(0, false)};
        sc.materials = {matte(0.2), matte(0.8)};
        auto far_pixels = [](const Image& img) {
            return count_pixels(img, [](int, int, const Rgb& c) { return c.r < 0.5; });
        };
        sc.objects = {Object{"near", 1, square(2, 1 + g)}, Object{"far", 0, square(2, 1)}};
        s.y.push_back(far_pixels(render(sc)));
        sc.objects = {Object{"near", 1, Plane{{0, 0, 1}, 1 + g}},
                      Object{"far", 0, Plane{{0, 0, 1}, 1}}};
        s.y2.push_back(far_pixels(render(sc)));
        s.x.push_back(g > 0 ? g : kZero);
    }
    s.break_x = 4.76837158203125e-7;  // 2^-21
    return s;
}

// Rays through shared edges and vertices, far from the origin: a flat grid mesh of cells the
// size of a pixel, each split along a diagonal, around x = T, seen by a tilted orthographic
// camera (rays at 17° to the normal, so no hit point is exact in float). Measured: pixels whose
// ray misses the mesh, which covers the whole view, with Embree's ROBUST flag on and off.
StabilitySeries shared_edges() {
    StabilitySeries s =
        series("Rays through shared mesh edges and vertices (watertightness)",
               "distance T of the mesh from the origin", "pixels that miss the mesh (of 64x64)",
               true, false, "without ROBUST, rays leak",
               "with ROBUST no ray leaks through a shared edge or vertex "
               "(Stability.RaysThroughSharedEdgesNeverLeakWithRobust)");
    s.key = "RTC_SCENE_FLAG_ROBUST on (the engine's default)";
    s.key2 = "ROBUST off";
    constexpr int kCells = 96;
    constexpr double kHalf = 1.5, kCell = 2 * kHalf / kCells;  // one pixel of the 2-wide view
    for (double T : {1.0, 10.0, 1e2, 1e3, 1e4, 1e5}) {
        TriangleMesh mesh;
        for (int j = 0; j <= kCells; ++j) {
            for (int i = 0; i <= kCells; ++i) {
                mesh.positions.push_back({T - kHalf + i * kCell, -kHalf + j * kCell, 0});
            }
        }
        const auto w = static_cast<std::uint32_t>(kCells + 1);
        for (std::uint32_t j = 0; j < kCells; ++j) {
            for (std::uint32_t i = 0; i < kCells; ++i) {
                const std::uint32_t v = j * w + i;
                mesh.triangles.push_back({v, v + 1, v + w + 1});
                mesh.triangles.push_back({v, v + w + 1, v + w});
            }
        }
        Scene sc = base_scene(64, 2);
        sc.camera = OrthographicCamera{{T + 1.2, 0.9, 5}, {T, 0, 0}, {0, 1, 0}, 2};
        sc.lights = {sun(0, false)};
        sc.materials = {matte(1)};
        sc.objects = {Object{"grid", 0, std::move(mesh)}};
        auto holes = [](const Image& img) {
            return count_pixels(img, [](int, int, const Rgb& c) { return c.r == 0; });
        };
        RenderOptions fragile;
        fragile.embree.robust = false;
        s.x.push_back(T);
        s.y.push_back(holes(render(sc)));
        s.y2.push_back(holes(render(sc, fragile)));
        if (!s.break_x && s.y2.back() > 0) s.break_x = T;
    }
    return s;
}

// Scene scale: the shadow a sphere casts on a plane, counted in plane pixels. The engine keeps
// POV-Ray's absolute 1e-3 shadow tolerance, so a scene much smaller than it loses its shadows
// (and a scene far from the origin widens it: Stability.NoAcne... checks there is no acne).
StabilitySeries scale() {
    StabilitySeries s =
        series("Scene scale (sphere over a plane, sun at 30 deg)", "scale", "shadowed plane pixels",
               true, false, "shadows lost below the 1e-3 tolerance",
               "no acne at any scale 1e-4..1e5, spheres and meshes (Stability.NoAcne...)");
    for (double k : {1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4, 1e5}) {
        Scene sc = base_scene(48, 6 * k);
        sc.camera = OrthographicCamera{{0, 0, 5 * k}, {0, 0, 0}, {0, 1, 0}, 6 * k};
        sc.lights = {sun(30, true)};
        sc.materials = {matte(0.5)};
        sc.objects = {Object{"ball", 0, Sphere{{0, 0, 2 * k}, k}},
                      Object{"wall", 0, Plane{{0, 0, 1}, 0}}};
        const int shadowed = count_pixels(render(sc), [](int x, int y, const Rgb& c) {
            const double px = ((x + 0.5) / 48 - 0.5) * 6, py = (0.5 - (y + 0.5) / 48) * 6;
            return px * px + py * py > 1.05 * 1.05 && c.r == 0;
        });
        s.x.push_back(k);
        s.y.push_back(shadowed);
        if (shadowed == 0 && k < 1) s.break_x = k;
    }
    return s;
}

// Coarse smooth meshes: the shadow terminator of a tessellated sphere against the analytic one.
StabilitySeries terminator() {
    StabilitySeries s =
        series("Shadow terminator of a smooth tessellated sphere", "segments around",
               "max |mesh - analytic sphere|", true, true, "",
               "smooth normals shade like the sphere, but facets self-shadow near the terminator");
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
                    err = std::max(err, std::abs(img.at(x, y).r - exact.at(x, y).r));
            }
        }
        s.x.push_back(nu);
        s.y.push_back(err);
    }
    return s;
}

// Two mirrors (ρm 0.9) facing each other, the camera between them: every ray bounces until the
// trace limit, so the work is exactly max_trace_level rays per pixel (one primary, the rest
// reflections) — linear,
// bounded, counted (RenderStats), not timed.
StabilitySeries facing_mirrors() {
    StabilitySeries s = series("Mirror facing mirror (8x8 pixels, rho_m 0.9)", "max_trace_level",
                               "rays per pixel (primary + reflections)", true, true,
                               "the format's maximum trace level",
                               "exactly 255 reflection rays per pixel at level 256, finite and "
                               "bounded (Stability.FacingMirrorsStopAtTheTraceLimit)");
    for (int level : {1, 2, 4, 8, 16, 32, 64, 128, 256}) {
        Scene sc = base_scene(8, 1);
        sc.camera = OrthographicCamera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 1};
        sc.max_trace_level = level;
        Material m;
        m.name = "m";
        m.mirror = Rgb{0.9, 0.9, 0.9};
        sc.materials = {m};
        sc.objects = {Object{"front", 0, Plane{{0, 0, 1}, -1}},
                      Object{"back", 0, Plane{{0, 0, 1}, 1}}};
        RenderStats stats;
        render(sc, {}, &stats);
        s.x.push_back(level);
        s.y.push_back(double(stats.total_rays()) / 64);
    }
    s.break_x = 256;
    return s;
}

}  // namespace cc::stability
