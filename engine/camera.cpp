#include "engine/camera.h"

#include <cmath>
#include <numbers>

namespace cc {

CameraModel::CameraModel(const Camera& camera, int width, int height)
    : inv_width_(1.0 / width), inv_height_(1.0 / height) {
    const double aspect = static_cast<double>(width) / height;
    std::visit(
        [&](const auto& c) {
            const Vec3 d = normalize(c.look_at - c.position);
            const Vec3 r = normalize(cross(d, c.up));
            const Vec3 u = cross(r, d);
            origin_ = c.position;
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, PerspectiveCamera>) {
                const double half = c.fov_degrees * std::numbers::pi / 360.0;
                R_ = r * aspect;
                U_ = u;
                D_ = d * (aspect / (2 * std::tan(half)));
            } else {
                orthographic_ = true;
                R_ = r * c.view_width;
                U_ = u * (c.view_width / aspect);
                D_ = d;
            }
        },
        camera);
}

Ray CameraModel::primary(double px, double py) const {
    const double x0 = px * inv_width_ - 0.5;
    const double y0 = 0.5 - py * inv_height_;
    if (orthographic_) return {origin_ + R_ * x0 + U_ * y0, normalize(D_)};
    return {origin_, normalize(D_ + R_ * x0 + U_ * y0)};
}

}  // namespace cc
