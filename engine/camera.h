// Primary rays, exactly POV-Ray 3.7's mapping (docs/povray-facts.md §2): pixel (i, j), j = 0 at
// the top, x0 = px/W − 0.5 and y0 = 0.5 − py/H where (px, py) is the sample position in pixel
// units ((i + 0.5, j + 0.5) for the pixel centre).
//   perspective:  origin = position,               direction = normalize(D + x0·R + y0·U)
//   orthographic: origin = position + x0·R + y0·U, direction = normalize(D)
// with d = normalize(look_at − position), r = normalize(d × up), u = r × d (right-handed),
// |R| = W/H, |U| = 1, |D| = |R| / (2 tan(fov/2)) for perspective;
// |R| = view_width, |U| = view_width·H/W for orthographic.
#pragma once

#include "engine/ray.h"
#include "scene/scene.h"

namespace cc {

class CameraModel {
  public:
    CameraModel(const Camera& camera, int width, int height);

    Ray primary(double px, double py) const;

    const Vec3& forward() const { return D_; }
    const Vec3& right() const { return R_; }
    const Vec3& up() const { return U_; }

  private:
    bool orthographic_ = false;
    Vec3 origin_, D_, R_, U_;
    double inv_width_, inv_height_;
};

}  // namespace cc
