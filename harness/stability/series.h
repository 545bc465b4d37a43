// The measurements behind the report's stability charts (harness/stability/charts.h), one
// function per regime, and the small scenes they share. Lighting-model regimes are in
// lighting.cpp, ray-casting and geometry regimes in geometry.cpp.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "harness/stability/charts.h"
#include "scene/scene.h"

namespace cc::stability {

// A series with no data yet: its title, axes, what happens at the break (where there is one)
// and what the stability tests assert in this regime.
inline StabilitySeries series(std::string regime, std::string x_label, std::string y_label,
                              bool log_x, bool log_y, std::string break_label,
                              std::string verdict) {
    StabilitySeries s;
    s.regime = std::move(regime);
    s.x_label = std::move(x_label);
    s.y_label = std::move(y_label);
    s.log_x = log_x;
    s.log_y = log_y;
    s.break_label = std::move(break_label);
    s.verdict = std::move(verdict);
    return s;
}

// A white directional light at theta degrees from the camera axis (−z), in the x–z plane.
inline Light sun(double theta_degrees, bool shadows) {
    const double t = theta_degrees * std::numbers::pi / 180;
    return Light{"sun", {1, 1, 1}, shadows, DirectionalLight{{-std::sin(t), 0, -std::cos(t)}}};
}

// A size×size image of an orthographic camera at z = 5 looking down −z at the origin.
inline Scene base_scene(int size, double view_width) {
    Scene s;
    s.source = "stability";
    s.image = {size, size, 1};
    s.camera = OrthographicCamera{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, view_width};
    return s;
}

inline Material matte(double rho) {
    Material m;
    m.name = "m";
    m.diffuse = Rgb{rho, rho, rho};
    return m;
}

// Lighting models.
StabilitySeries grazing();
StabilitySeries exponent();
StabilitySeries blinn_opposite();
StabilitySeries light_distance();
StabilitySeries spot_edge();
StabilitySeries area_size();

// Ray casting and geometry.
StabilitySeries degenerate_triangles();
StabilitySeries coincident_surfaces();
StabilitySeries shared_edges();
StabilitySeries scale();
StabilitySeries terminator();
StabilitySeries facing_mirrors();

}  // namespace cc::stability
