// Primary rays against the closed form of docs/povray-facts.md §2.1: pixel (i, j) is sampled
// at its centre, row 0 is the top row, x0 = (i + 0.5)/W − 0.5, y0 = 0.5 − (j + 0.5)/H;
// d = normalize(look_at − position), r = normalize(d × up), u = r × d;
// perspective:  |R| = W/H, |U| = 1, |D| = |R| / (2 tan(fov/2)),
//               origin = position, direction = normalize(D + x0·R + y0·U);
// orthographic: |R| = view_width, |U| = view_width·H/W,
//               origin = position + x0·R + y0·U, direction = d.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/camera.h"

namespace cc {
namespace {

constexpr double kEps = 1e-12;

void expect_vec_near(const Vec3& got, const Vec3& want, double eps, const char* what) {
    EXPECT_NEAR(got.x, want.x, eps) << what;
    EXPECT_NEAR(got.y, want.y, eps) << what;
    EXPECT_NEAR(got.z, want.z, eps) << what;
}

double degrees_between(const Vec3& a, const Vec3& b) {
    return std::acos(std::clamp(dot(normalize(a), normalize(b)), -1.0, 1.0)) * 180.0 /
           std::numbers::pi;
}

struct Frame {
    Vec3 d, r, u;
};

Frame frame_of(const Vec3& position, const Vec3& look_at, const Vec3& up) {
    const Vec3 d = normalize(look_at - position);
    const Vec3 r = normalize(cross(d, up));
    return {d, r, cross(r, d)};
}

// Every pixel centre of a W×H perspective camera against the closed form.
void check_perspective(const PerspectiveCamera& cam, int W, int H) {
    const CameraModel model(cam, W, H);
    const Frame f = frame_of(cam.position, cam.look_at, cam.up);
    const double aspect = static_cast<double>(W) / H;
    const double half = cam.fov_degrees * std::numbers::pi / 360.0;
    const Vec3 R = f.r * aspect;
    const Vec3 U = f.u;
    const Vec3 D = f.d * (aspect / (2 * std::tan(half)));

    EXPECT_NEAR(length(model.right()), aspect, kEps);
    EXPECT_NEAR(length(model.up()), 1.0, kEps);
    EXPECT_NEAR(length(model.forward()), aspect / (2 * std::tan(half)), kEps);
    expect_vec_near(model.right(), R, kEps, "R");
    expect_vec_near(model.up(), U, kEps, "U");
    expect_vec_near(model.forward(), D, kEps, "D");

    for (int j = 0; j < H; ++j) {
        for (int i = 0; i < W; ++i) {
            const double x0 = (i + 0.5) / W - 0.5;
            const double y0 = 0.5 - (j + 0.5) / H;
            const Ray ray = model.primary(i + 0.5, j + 0.5);
            expect_vec_near(ray.origin, cam.position, kEps, "origin");
            expect_vec_near(ray.direction, normalize(D + R * x0 + U * y0), kEps, "direction");
            EXPECT_NEAR(length(ray.direction), 1.0, kEps);
        }
    }
}

// Every pixel centre of a W×H orthographic camera against the closed form.
void check_orthographic(const OrthographicCamera& cam, int W, int H) {
    const CameraModel model(cam, W, H);
    const Frame f = frame_of(cam.position, cam.look_at, cam.up);
    const Vec3 R = f.r * cam.view_width;
    const Vec3 U = f.u * (cam.view_width * H / W);
    expect_vec_near(model.right(), R, kEps, "R");
    expect_vec_near(model.up(), U, kEps, "U");
    for (int j = 0; j < H; ++j) {
        for (int i = 0; i < W; ++i) {
            const double x0 = (i + 0.5) / W - 0.5;
            const double y0 = 0.5 - (j + 0.5) / H;
            const Ray ray = model.primary(i + 0.5, j + 0.5);
            expect_vec_near(ray.origin, cam.position + R * x0 + U * y0, kEps, "origin");
            expect_vec_near(ray.direction, f.d, kEps, "direction");
        }
    }
}

TEST(CameraTest, PerspectiveSquareMatchesClosedForm) {
    check_perspective({{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 60}, 8, 8);
}

TEST(CameraTest, PerspectiveNonSquareMatchesClosedForm) {
    check_perspective({{0, 1.5, 5}, {0, 0.5, 0}, {0, 1, 0}, 50}, 16, 9);
    check_perspective({{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90}, 5, 11);  // portrait
}

TEST(CameraTest, PerspectiveNonTrivialFrameMatchesClosedForm) {
    // up is not perpendicular to the view direction; the frame is re-orthogonalised.
    const PerspectiveCamera cam{{1, 2, 3}, {-2, 0.5, 1}, {0.3, 1, 0.2}, 73};
    check_perspective(cam, 13, 7);
    const CameraModel model(cam, 13, 7);
    EXPECT_NEAR(dot(model.right(), model.forward()), 0, kEps);
    EXPECT_NEAR(dot(model.up(), model.forward()), 0, kEps);
    EXPECT_NEAR(dot(model.up(), model.right()), 0, kEps);
    // The image's up leans towards the given up vector.
    EXPECT_GT(dot(model.up(), cam.up), 0);
}

TEST(CameraTest, PerspectiveHorizontalFovSpansImageEdges) {
    // The rays through the left and right image edges (px = 0 and px = W, mid height) are
    // fov apart: the field of view is horizontal, measured on |R| = W/H.
    for (const double fov : {10.0, 50.0, 90.0, 150.0}) {
        const PerspectiveCamera cam{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, fov};
        const CameraModel model(cam, 20, 10);
        const Ray left = model.primary(0, 5), right = model.primary(20, 5);
        EXPECT_NEAR(degrees_between(left.direction, right.direction), fov, 1e-9) << fov;
        // Vertical FOV = 2 atan(|U| / (2|D|)) = 2 atan(tan(fov/2) · H/W).
        const Ray top = model.primary(10, 0), bottom = model.primary(10, 10);
        const double vfov =
            2 * std::atan(std::tan(fov * std::numbers::pi / 360) * 0.5) * 180 / std::numbers::pi;
        EXPECT_NEAR(degrees_between(top.direction, bottom.direction), vfov, 1e-9) << fov;
    }
}

TEST(CameraTest, PerspectiveImageCentreLooksAtTarget) {
    const PerspectiveCamera cam{{1, 2, 3}, {-2, 0.5, 1}, {0, 1, 0}, 40};
    const CameraModel model(cam, 6, 4);
    expect_vec_near(model.primary(3, 2).direction, normalize(cam.look_at - cam.position), kEps,
                    "centre");
}

TEST(CameraTest, RowZeroIsTopAndColumnZeroIsLeft) {
    // Right-handed, +y up, looking down −z: right is +x.
    const PerspectiveCamera cam{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60};
    const CameraModel model(cam, 4, 3);
    expect_vec_near(normalize(model.right()), {1, 0, 0}, kEps, "right");
    expect_vec_near(model.up(), {0, 1, 0}, kEps, "up");
    const Ray top_left = model.primary(0.5, 0.5);
    const Ray bottom_right = model.primary(3.5, 2.5);
    EXPECT_GT(top_left.direction.y, 0);
    EXPECT_LT(top_left.direction.x, 0);
    EXPECT_LT(bottom_right.direction.y, 0);
    EXPECT_GT(bottom_right.direction.x, 0);

    const OrthographicCamera ortho{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 4};
    const CameraModel om(ortho, 4, 3);
    expect_vec_near(om.primary(0.5, 0.5).origin, {-1.5, 1, 0}, kEps, "ortho top left");
    expect_vec_near(om.primary(3.5, 2.5).origin, {1.5, -1, 0}, kEps, "ortho bottom right");
}

TEST(CameraTest, OrthographicMatchesClosedForm) {
    check_orthographic({{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 2.4}, 32, 24);
    check_orthographic({{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 3}, 9, 17);
    check_orthographic({{1, 2, 3}, {-2, 0.5, 1}, {0.3, 1, 0.2}, 1.7}, 11, 5);
}

TEST(CameraTest, OrthographicWidthAndHeight) {
    // The image spans view_width across and view_width·H/W down, on the plane through the
    // position perpendicular to the view direction.
    const OrthographicCamera cam{{1, 2, 3}, {-2, 0.5, 1}, {0.3, 1, 0.2}, 2.5};
    const int W = 10, H = 4;
    const CameraModel model(cam, W, H);
    const Vec3 left = model.primary(0, 2).origin, right = model.primary(W, 2).origin;
    const Vec3 top = model.primary(5, 0).origin, bottom = model.primary(5, H).origin;
    EXPECT_NEAR(length(right - left), 2.5, kEps);
    EXPECT_NEAR(length(top - bottom), 2.5 * H / W, kEps);
    const Vec3 d = normalize(cam.look_at - cam.position);
    EXPECT_NEAR(dot(right - left, d), 0, kEps);
    EXPECT_NEAR(dot(top - bottom, d), 0, kEps);
    expect_vec_near(model.primary(5, 2).origin, cam.position, kEps, "centre");
    // Every ray is parallel to the view direction and unit length.
    expect_vec_near(model.primary(0.5, 3.5).direction, d, kEps, "direction");
}

}  // namespace
}  // namespace cc
