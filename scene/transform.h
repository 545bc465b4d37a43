// Affine transforms applied at load time, so the scene model holds world-space geometry only.
#pragma once

#include <array>

#include "core/vec3.h"

namespace cc {

class Affine {
  public:
    static Affine identity();
    static Affine translate(const Vec3& t);
    static Affine scale(const Vec3& s);
    // Right-handed rotation by `degrees` about the unit `axis` (Rodrigues' formula).
    static Affine rotate(const Vec3& axis, double degrees);

    // this ∘ other: apply `other` first, then this.
    Affine operator*(const Affine& other) const;

    Vec3 point(const Vec3& p) const;
    Vec3 vector(const Vec3& v) const;
    // Normals transform by the inverse transpose of the linear part (unnormalised result).
    Vec3 normal(const Vec3& n) const;

    double determinant() const;
    // Uniform scale factor if the linear part is a rotation times a uniform scale, else 0.
    double similarity_scale() const;

  private:
    std::array<std::array<double, 4>, 3> m_{};  // rows; last column is the translation
};

}  // namespace cc
