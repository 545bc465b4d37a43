#include "scene/transform.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cc {

Affine Affine::identity() {
    Affine a;
    for (int i = 0; i < 3; ++i) a.m_[i][i] = 1;
    return a;
}

Affine Affine::translate(const Vec3& t) {
    Affine a = identity();
    a.m_[0][3] = t.x;
    a.m_[1][3] = t.y;
    a.m_[2][3] = t.z;
    return a;
}

Affine Affine::scale(const Vec3& s) {
    Affine a;
    a.m_[0][0] = s.x;
    a.m_[1][1] = s.y;
    a.m_[2][2] = s.z;
    return a;
}

Affine Affine::rotate(const Vec3& axis, double degrees) {
    const Vec3 k = normalize(axis);
    const double angle = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    Affine a;
    a.m_[0] = {t * k.x * k.x + c, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y, 0};
    a.m_[1] = {t * k.x * k.y + s * k.z, t * k.y * k.y + c, t * k.y * k.z - s * k.x, 0};
    a.m_[2] = {t * k.x * k.z - s * k.y, t * k.y * k.z + s * k.x, t * k.z * k.z + c, 0};
    return a;
}

Affine Affine::operator*(const Affine& o) const {
    Affine r;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 4; ++j) {
            double v = (j == 3) ? m_[i][3] : 0.0;
            for (int k = 0; k < 3; ++k) v += m_[i][k] * o.m_[k][j];
            r.m_[i][j] = v;
        }
    }
    return r;
}

Vec3 Affine::vector(const Vec3& v) const {
    return {m_[0][0] * v.x + m_[0][1] * v.y + m_[0][2] * v.z,
            m_[1][0] * v.x + m_[1][1] * v.y + m_[1][2] * v.z,
            m_[2][0] * v.x + m_[2][1] * v.y + m_[2][2] * v.z};
}

Vec3 Affine::point(const Vec3& p) const {
    return vector(p) + Vec3{m_[0][3], m_[1][3], m_[2][3]};
}

Vec3 Affine::normal(const Vec3& n) const {
    // The cofactor matrix is det·M⁻ᵀ; its sign and scale do not matter once normalised, but a
    // negative determinant would flip the normal, so multiply by sign(det).
    const auto& m = m_;
    const Vec3 c0 = cross(Vec3{m[0][1], m[1][1], m[2][1]}, Vec3{m[0][2], m[1][2], m[2][2]});
    const Vec3 c1 = cross(Vec3{m[0][2], m[1][2], m[2][2]}, Vec3{m[0][0], m[1][0], m[2][0]});
    const Vec3 c2 = cross(Vec3{m[0][0], m[1][0], m[2][0]}, Vec3{m[0][1], m[1][1], m[2][1]});
    const Vec3 r = c0 * n.x + c1 * n.y + c2 * n.z;
    return determinant() < 0 ? -r : r;
}

double Affine::determinant() const {
    const auto& m = m_;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

double Affine::similarity_scale() const {
    const Vec3 cols[3] = {vector({1, 0, 0}), vector({0, 1, 0}), vector({0, 0, 1})};
    const double s = length(cols[0]);
    if (s == 0) return 0;
    constexpr double kRel = 1e-12;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(length(cols[i]) - s) > kRel * s) return 0;
        for (int j = i + 1; j < 3; ++j) {
            if (std::abs(dot(cols[i], cols[j])) > kRel * s * s) return 0;
        }
    }
    return s;
}

}  // namespace cc
