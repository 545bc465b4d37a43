// Wavefront OBJ files as triangle meshes, read with tinyobjloader (2.0.0rc10 on Debian 12).
//
// tinyobjloader reads numbers leniently: "v a b c" and "v nan" become 0, "v 1e309" infinity,
// a face index 4294967297 wraps to 1, and its ear clipping is quadratic in a polygon's vertices.
// So the bytes are scanned first, line by line as tinyobjloader splits them, and the lines it
// reads leniently are checked (docs/scene-format.md §12.4, OBJ files):
//   v   x y z, then optionally w or r g b: numbers (std::from_chars, the whole token), finite,
//       |value| <= kMaxAbsCoordinate (scene/limits.h);
//   vn  x y z: the same, and not all zero (as float, the precision tinyobjloader keeps);
//   vt  u [v [w]]: the same bound;
//   f   3 to kMaxObjPolygonVertices corners i, i/j, i//k or i/j/k: integers that fit in 32 bits,
//       not 0, each naming an existing v, vt or vn line (negative: relative to the lines before);
//   the triangles the faces make at most `max_triangles`.
// Then tinyobjloader reads the file, and the values it stored are checked again against the same
// bounds (its parser is not std::from_chars). Every refusal names the line and its text.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace cc {

// Polygons with more corners are refused. tinyobjloader's ear clipping is quadratic in a
// polygon's corners (measured: a 100 000-corner polygon takes 30 s; per triangle, a 1024-gon
// costs 3.5 times a quad, a 256-gon 1.5 times), so the bound keeps reading linear in the file.
inline constexpr std::size_t kMaxObjPolygonVertices = 256;

// What was expected of the file, and where it is not so (a line and its text, when there is
// one): the loader names the file between the two.
class ObjMeshError : public std::runtime_error {
  public:
    ObjMeshError(std::string expected, std::string detail)
        : std::runtime_error(expected + (detail.empty() ? "" : ": " + detail)),
          expected_(std::move(expected)),
          detail_(std::move(detail)) {}
    const std::string& expected() const { return expected_; }
    const std::string& detail() const { return detail_; }

  private:
    std::string expected_, detail_;
};

// The mesh of an OBJ file's bytes. All groups and objects merge into one mesh; each distinct
// (vertex, normal) pair becomes one vertex, numbered in the order the faces first use it.
// Throws ObjMeshError for everything above, a file tinyobjloader reads with a warning, a normal
// on some corners only, no face, or more than `max_triangles` triangles.
TriangleMesh parse_obj_mesh(std::string_view bytes, std::size_t max_triangles);

}  // namespace cc
