// A version 4 scene with one light field above a sphere, for the loader's and the exporters'
// tests of the light field.
#pragma once

#include <nlohmann/json.hpp>

namespace cc {

// The light "panel" over the rectangle (0.5, 3, 1) ± (1, 0, 0) ± (0, 0, 0.75), emitting down,
// of intensity `intensity`, with the table given; a white sphere below it.
inline nlohmann::json light_field_scene(const nlohmann::json& intensity, int u_cells, int v_cells,
                                        int theta_cells, int phi_cells,
                                        const nlohmann::json& radiance) {
    return {{"crosscheck_scene", 4},
            {"image", {{"width", 8}, {"height", 6}}},
            {"camera",
             {{"type", "perspective"},
              {"position", {0, 2, 6}},
              {"look_at", {0, 0.8, 0}},
              {"up", {0, 1, 0}},
              {"fov_degrees", 45}}},
            {"lights",
             {{{"name", "panel"},
               {"type", "light_field"},
               {"intensity", intensity},
               {"shadows", true},
               {"center", {0.5, 3, 1}},
               {"axis1", {2, 0, 0}},
               {"axis2", {0, 0, 1.5}},
               {"samples", 3},
               {"seed", 9},
               {"interpolation", "closest"},
               {"table",
                {{"u_cells", u_cells},
                 {"v_cells", v_cells},
                 {"theta_cells", theta_cells},
                 {"phi_cells", phi_cells},
                 {"radiance", radiance}}}}}},
            {"materials", {{"white", {{"diffuse", {0.8, 0.8, 0.8}}}}}},
            {"objects",
             {{{"name", "ball"},
               {"type", "sphere"},
               {"center", {0, 1, 0}},
               {"radius", 1},
               {"material", "white"}}}}};
}

}  // namespace cc
