// Binary glTF 2.0 files (.glb; Khronos, "glTF 2.0 Specification", §4.4 GLB File Format) as
// triangle meshes, read and written with tinygltf. A .glb's vertex data is a binary chunk that
// is read as it lies, where an OBJ's text must be parsed number by number: a 10⁶-triangle mesh
// is read in milliseconds rather than about a second (docs/performance.md §4).
//
// What is read, every other case refused (GlbMeshError names it):
//   - the file's one buffer is its own binary chunk (no buffer refers to a URI, so nothing
//     outside the file is read);
//   - no extension is required (extensionsRequired is empty: no Draco, no quantization);
//   - every primitive of every mesh, in order, merges into one mesh; a mesh is used by at most
//     one node and no node carries a transform (the meshes are read at their own coordinates);
//   - each primitive draws TRIANGLES (mode 4), has no morph targets, and has a POSITION accessor
//     of float VEC3; either every primitive has a float VEC3 NORMAL or none has;
//   - indices, when present, are unsigned byte, short or int scalars below the primitive's vertex
//     count; without them the vertices are taken three by three; no accessor is sparse, every
//     accessor lies inside its buffer view and every view inside the buffer;
//   - materials, texture coordinates, colours, images and the rest are ignored: the scene gives
//     the material;
//   - every POSITION value finite with |x| <= kMaxAbsCoordinate (scene/limits.h), every NORMAL
//     finite and not zero (the accessor and element named);
//   - bounded before anything is allocated: the JSON chunk nested at most kMaxGlbJsonDepth deep,
//     at most max_triangles triangles and 3 vertices per triangle of that limit, and at most one
//     accessor element read per byte of the file (primitives naming the same POSITION and
//     NORMAL accessors share their vertices, read once).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace cc {

// The deepest nesting of arrays and objects in a .glb's JSON chunk (the root object is level 1).
// glTF's own objects nest less than 10 deep; the rest is room for "extras" and extensions.
inline constexpr std::size_t kMaxGlbJsonDepth = 64;

// Vertices per triangle of the triangle limit: an unindexed mesh takes three per triangle.
inline constexpr std::size_t kMaxGlbVerticesPerTriangle = 3;

class GlbMeshError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The mesh of a .glb file's bytes; positions and normals widened from float exactly.
// Throws GlbMeshError naming what is not read (see above) or a mesh over the bounds.
TriangleMesh parse_glb_mesh(std::string_view bytes, std::size_t max_triangles);

// A .glb file of one mesh with one indexed primitive: positions (and normals, when the mesh has
// them) rounded to float, indices as unsigned int.
std::string glb_mesh_bytes(const TriangleMesh& mesh);

}  // namespace cc
