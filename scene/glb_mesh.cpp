#include "scene/glb_mesh.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "scene/limits.h"

namespace cc {
namespace {

[[noreturn]] void refuse(const std::string& what) {
    throw GlbMeshError(what);
}

// tinygltf reads a buffer's URI through these callbacks: the read refuses (with the reason; the
// existence test says yes so that tinygltf asks for the read), so that a .glb cannot make the
// loader read a file outside the scene's folder.
bool file_exists(const std::string&, void*) {
    return true;
}
std::string no_expansion(const std::string& path, void*) {
    return path;
}
bool no_file_read(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
    if (err) *err += "a buffer refers to " + path + "; only the file's own binary chunk is read\n";
    return false;
}
bool no_file_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
    return false;
}
// Images are not decoded: the scene gives the material.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
    return true;
}

bool is_identity(const tinygltf::Node& node) {
    auto all = [](const std::vector<double>& v, std::vector<double> want) {
        return v.empty() || v == want;
    };
    return all(node.translation, {0, 0, 0}) && all(node.rotation, {0, 0, 0, 1}) &&
           all(node.scale, {1, 1, 1}) &&
           all(node.matrix, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
}

// An accessor's elements: element `i` starts at `base + i * stride`, inside the buffer (checked
// once, by accessor_view).
struct View {
    const tinygltf::Accessor* accessor = nullptr;
    const unsigned char* base = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
};

View accessor_view(const tinygltf::Model& model, int index, const std::string& what) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        refuse(what + " names accessor " + std::to_string(index) + ", which does not exist");
    }
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    if (a.sparse.isSparse) refuse(what + " is a sparse accessor");
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size()) {
        refuse(what + " has no buffer view");
    }
    const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model.buffers.size()) {
        refuse(what + "'s buffer view has no buffer");
    }
    const auto& data = model.buffers[static_cast<std::size_t>(v.buffer)].data;
    const int element =
        tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType)) *
        tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    const int stride = a.ByteStride(v);
    if (element <= 0 || stride < element) refuse(what + " has an invalid byte stride");
    // The count is bounded before the span is computed: a count near 2^64 would wrap it.
    if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset ||
        a.byteOffset > v.byteLength ||
        (a.count > 0 && a.count - 1 > (v.byteLength - a.byteOffset) / std::size_t(stride)) ||
        (a.count > 0 && (a.count - 1) * std::size_t(stride) + std::size_t(element) >
                            v.byteLength - a.byteOffset)) {
        refuse(what + " does not lie inside its buffer");
    }
    return {&a, data.data() + v.byteOffset + a.byteOffset, std::size_t(stride), a.count};
}

// A float VEC3 accessor's view.
View vec3_view(const tinygltf::Model& model, int index, const std::string& what) {
    const View view = accessor_view(model, index, what);
    const tinygltf::Accessor& a = *view.accessor;
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.type != TINYGLTF_TYPE_VEC3 ||
        a.normalized) {
        refuse(what + " is not a float VEC3 accessor");
    }
    return view;
}

std::string format_vec3(const float (&xyz)[3]) {
    char text[96];
    std::snprintf(text, sizeof text, "(%g, %g, %g)", double(xyz[0]), double(xyz[1]),
                  double(xyz[2]));
    return text;
}

// Appends the elements of a float VEC3 view to `out`: positions finite and within
// kMaxAbsCoordinate, normals finite and not zero (docs/scene-format.md §12.4).
void append_vec3(const View& view, bool normals, const std::string& what, std::vector<Vec3>& out) {
    for (std::size_t i = 0; i < view.count; ++i) {
        float xyz[3];
        std::memcpy(xyz, view.base + i * view.stride, sizeof xyz);
        const bool ok = normals ? std::isfinite(xyz[0]) && std::isfinite(xyz[1]) &&
                                      std::isfinite(xyz[2]) &&
                                      !(xyz[0] == 0 && xyz[1] == 0 && xyz[2] == 0)
                                : std::abs(xyz[0]) <= kMaxAbsCoordinate &&
                                      std::abs(xyz[1]) <= kMaxAbsCoordinate &&
                                      std::abs(xyz[2]) <= kMaxAbsCoordinate;
        if (!ok) {
            refuse(what + " element " + std::to_string(i) + " is " + format_vec3(xyz) +
                   (normals ? ", expected a finite, non-zero normal"
                            : ", expected finite coordinates with |x| <= 1e6"));
        }
        out.push_back({xyz[0], xyz[1], xyz[2]});
    }
}

// A GLB's JSON chunk nested deeper than kMaxGlbJsonDepth is refused before tinygltf parses it:
// tinygltf reads JSON values recursively (a 30 KB chunk nested 15 000 deep overflows the stack).
// The scan is a loop over the chunk's bytes, brackets inside strings not counted. The chunk is
// where tinygltf finds it (GLB header: magic, version, length; then the chunk's length, type);
// a file without it is left to tinygltf to refuse.
void check_json_depth(std::string_view bytes) {
    constexpr std::size_t kHeader = 20;
    if (bytes.size() < kHeader || bytes.substr(0, 4) != "glTF") return;
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, sizeof length);
    const std::size_t end = kHeader + std::min<std::size_t>(length, bytes.size() - kHeader);
    std::size_t depth = 0;
    bool in_string = false, escaped = false;
    for (std::size_t i = kHeader; i < end; ++i) {
        const char c = bytes[i];
        if (in_string) {
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxGlbJsonDepth) {
                refuse("its JSON chunk nests deeper than " + std::to_string(kMaxGlbJsonDepth) +
                       " levels (byte offset " + std::to_string(i) + " of the file opens level " +
                       std::to_string(depth) + ")");
            }
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

// Index `i` of an unsigned scalar accessor.
std::uint32_t index_at(const View& view, std::size_t i) {
    const unsigned char* p = view.base + i * view.stride;
    switch (view.accessor->componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, sizeof v);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, sizeof v);
            return v;
        }
    }
}

}  // namespace

TriangleMesh parse_glb_mesh(std::string_view bytes, std::size_t max_triangles) {
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) refuse("it is over 4 GiB");
    check_json_depth(bytes);
    tinygltf::TinyGLTF reader;
    reader.SetFsCallbacks({file_exists, no_expansion, no_file_read, no_file_write, nullptr});
    reader.SetImageLoader(skip_image, nullptr);
    tinygltf::Model model;
    std::string error, warning;
    bool loaded = false;
    // tinygltf 2.7 can throw on a malformed file, not only return false: std::out_of_range
    // from a vector's at() (found by tests/fuzz/glb_mesh_fuzzer.cpp; the input is
    // tests/fuzz/glb_corpus/regression-tinygltf-out-of-range.glb).
    try {
        loaded = reader.LoadBinaryFromMemory(&model, &error, &warning,
                                             reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()));
    } catch (const std::exception& e) {
        error = std::string("it threw ") + e.what();
    }
    if (!loaded) {
        while (!error.empty() && error.back() == '\n') error.pop_back();
        refuse("tinygltf cannot read it: " + error);
    }
    if (!model.extensionsRequired.empty()) {
        refuse("it requires extension " + model.extensionsRequired.front());
    }
    for (std::size_t b = 0; b < model.buffers.size(); ++b) {
        if (!model.buffers[b].uri.empty()) {
            refuse("buffer " + std::to_string(b) +
                   " refers to a URI; only the file's own "
                   "binary chunk is read");
        }
    }
    std::vector<int> users(model.meshes.size(), 0);
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const tinygltf::Node& node = model.nodes[i];
        const std::string who = "node " + std::to_string(i);
        if (!is_identity(node)) refuse(who + " carries a transform");
        if (node.skin >= 0) refuse(who + " is skinned");
        if (node.mesh >= 0 && static_cast<std::size_t>(node.mesh) < users.size() &&
            ++users[static_cast<std::size_t>(node.mesh)] > 1) {
            refuse("mesh " + std::to_string(node.mesh) + " is used by more than one node");
        }
    }
    // Every primitive checked, and the mesh's size known, before anything is allocated.
    struct Primitive {
        std::string who;
        std::pair<int, int> key;  // POSITION and NORMAL (-1: none) accessors: shared vertices
        View positions, normals, indices;
        std::size_t corners = 0;
    };
    std::vector<Primitive> plan;
    bool smooth = false;
    std::size_t triangles = 0;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const auto& primitives = model.meshes[m].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            const tinygltf::Primitive& prim = primitives[p];
            Primitive q;
            q.who = "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
            const std::string& who = q.who;
            if (prim.mode != TINYGLTF_MODE_TRIANGLES) refuse(who + " does not draw triangles");
            if (!prim.targets.empty()) refuse(who + " has morph targets");
            const auto position = prim.attributes.find("POSITION");
            if (position == prim.attributes.end()) refuse(who + " has no POSITION");
            const auto normal = prim.attributes.find("NORMAL");
            const bool has_normals = normal != prim.attributes.end();
            if (!plan.empty() && has_normals != smooth) {
                refuse(who + (has_normals ? " has" : " has no") +
                       " NORMAL, unlike the primitives before it (a normal on every vertex or "
                       "on none)");
            }
            smooth = has_normals;
            q.key = {position->second, has_normals ? normal->second : -1};
            q.positions = vec3_view(model, position->second, who + "'s POSITION");
            if (has_normals) {
                q.normals = vec3_view(model, normal->second, who + "'s NORMAL");
                if (q.normals.count != q.positions.count) {
                    refuse(who + " has a NORMAL count unlike its POSITION count");
                }
            }
            q.corners = q.positions.count;
            if (prim.indices >= 0) {
                q.indices = accessor_view(model, prim.indices, who + "'s indices");
                const int component = q.indices.accessor->componentType;
                if (q.indices.accessor->type != TINYGLTF_TYPE_SCALAR ||
                    (component != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                     component != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                     component != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
                    refuse(who + "'s indices are not unsigned byte, short or int scalars");
                }
                q.corners = q.indices.count;
            }
            if (q.corners % 3 != 0) refuse(who + " has a corner count that is not a multiple of 3");
            triangles += q.corners / 3;
            if (triangles > max_triangles) {
                refuse("it has more than " + std::to_string(max_triangles) + " triangles");
            }
            plan.push_back(std::move(q));
        }
    }
    // Primitives that name the same POSITION and NORMAL accessors share their vertices: a file
    // of 400 primitives over one 10^5-vertex accessor would otherwise hold 400 copies of it. The
    // work is bounded too: the elements read (each primitive's corners, each distinct accessor's
    // vertices once) at most one per byte of the file, which a file whose primitives read
    // their own data always meets (an element takes at least one byte).
    std::map<std::pair<int, int>, std::size_t> first_vertex;
    std::size_t vertices = 0, elements = 0;
    for (const Primitive& q : plan) {
        elements += q.corners;
        if (first_vertex.emplace(q.key, vertices).second) {
            vertices += q.positions.count;
            elements += q.positions.count * (smooth ? 2 : 1);
        }
    }
    const std::size_t max_vertices = kMaxGlbVerticesPerTriangle * max_triangles;
    if (vertices > max_vertices) {
        refuse("it has " + std::to_string(vertices) + " vertices, more than " +
               std::to_string(max_vertices) + " (3 per triangle of the limit)");
    }
    if (elements > bytes.size()) {
        refuse("it reads " + std::to_string(elements) +
               " accessor elements (each primitive's indices, or its vertices without them, and "
               "each POSITION and NORMAL accessor once), more than its " +
               std::to_string(bytes.size()) + " bytes: at most one element per byte");
    }
    TriangleMesh mesh;
    mesh.positions.reserve(vertices);
    if (smooth) mesh.normals.reserve(vertices);
    mesh.triangles.reserve(triangles);
    std::map<std::pair<int, int>, std::size_t> read;
    for (const Primitive& q : plan) {
        auto [at, fresh] = read.emplace(q.key, mesh.positions.size());
        if (fresh) {
            append_vec3(q.positions, false,
                        q.who + "'s POSITION (accessor " + std::to_string(q.key.first) + ")",
                        mesh.positions);
            if (smooth) {
                append_vec3(q.normals, true,
                            q.who + "'s NORMAL (accessor " + std::to_string(q.key.second) + ")",
                            mesh.normals);
            }
        }
        const std::size_t first = at->second, count = q.positions.count;
        for (std::size_t c = 0; c < q.corners; c += 3) {
            std::array<std::uint32_t, 3> tri{};
            for (std::size_t k = 0; k < 3; ++k) {
                const std::uint32_t i = q.indices.accessor ? index_at(q.indices, c + k)
                                                           : static_cast<std::uint32_t>(c + k);
                if (i >= count) {
                    refuse(q.who + "'s index " + std::to_string(i) + " is not below its " +
                           std::to_string(count) + " vertices");
                }
                tri[k] = static_cast<std::uint32_t>(first + i);
            }
            mesh.triangles.push_back(tri);
        }
    }
    if (mesh.triangles.empty()) refuse("it has no triangle");
    return mesh;
}

std::string glb_mesh_bytes(const TriangleMesh& mesh) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "crosscheck";
    tinygltf::Buffer buffer;
    auto& data = buffer.data;
    auto add_view = [&](const void* src, std::size_t size, int target) {
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = data.size();
        v.byteLength = size;
        v.target = target;
        const auto* b = static_cast<const unsigned char*>(src);
        data.insert(data.end(), b, b + size);
        data.resize((data.size() + 3) / 4 * 4, 0);  // 4-byte alignment of the next view
        model.bufferViews.push_back(v);
        return static_cast<int>(model.bufferViews.size() - 1);
    };
    auto add_accessor = [&](int view, int component, int type, std::size_t count) {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.componentType = component;
        a.type = type;
        a.count = count;
        model.accessors.push_back(a);
        return static_cast<int>(model.accessors.size() - 1);
    };
    // The values as float, with their bounds (glTF requires them on POSITION; allowed on any).
    auto add_vec3 = [&](const std::vector<Vec3>& values) {
        std::vector<float> f;
        f.reserve(values.size() * 3);
        std::vector<double> lo(3, std::numeric_limits<double>::max()),
            hi(3, std::numeric_limits<double>::lowest());
        for (const Vec3& v : values) {
            f.insert(f.end(), {float(v.x), float(v.y), float(v.z)});
            for (std::size_t k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], double(f[f.size() - 3 + k]));
                hi[k] = std::max(hi[k], double(f[f.size() - 3 + k]));
            }
        }
        const int view = add_view(f.data(), f.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
        const int a =
            add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, values.size());
        model.accessors.back().minValues = lo;
        model.accessors.back().maxValues = hi;
        return a;
    };
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = add_vec3(mesh.positions);
    if (!mesh.normals.empty()) prim.attributes["NORMAL"] = add_vec3(mesh.normals);
    const int index_view =
        add_view(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]),
                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    prim.indices = add_accessor(index_view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                TINYGLTF_TYPE_SCALAR, mesh.triangles.size() * 3);
    model.buffers.push_back(std::move(buffer));
    tinygltf::Mesh m;
    m.primitives.push_back(prim);
    model.meshes.push_back(m);
    tinygltf::Node node;
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true)) {
        throw std::runtime_error("glb_mesh_bytes: tinygltf could not write the mesh");
    }
    return std::move(out).str();
}

}  // namespace cc
