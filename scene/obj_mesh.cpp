#include "scene/obj_mesh.h"

#include <tiny_obj_loader.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <istream>
#include <limits>
#include <sstream>
#include <streambuf>
#include <unordered_map>
#include <vector>

#include "scene/limits.h"

namespace cc {
namespace {

constexpr const char* kReads = "an OBJ file crosscheck reads";
static_assert(kMaxAbsCoordinate == 1e6, "the messages below state the bound as 1e6");
constexpr const char* kBound = "1e6";

// The kinds of line tinyobjloader reads leniently, told apart as it does (its LoadObj: the
// keyword after leading spaces and tabs, then a space or a tab).
enum class Kind { kOther, kVertex, kNormal, kTexcoord, kFace };
constexpr std::array<const char*, 5> kKindNames = {"", "v", "vn", "vt", "f"};

bool is_space(char c) {
    return c == ' ' || c == '\t';
}

// Calls f(number, text) for each line as tinyobjloader's safeGetline splits them: at "\n", "\r"
// or "\r\n", the last one without an ending too; numbered from 1. (Loops by hand: the scan
// is a pass over every byte of files of tens of MB, and string_view::find_first_of tests each
// byte against its set through char_traits.)
template <typename F>
void for_each_line(std::string_view bytes, F&& f) {
    const char* p = bytes.data();
    const std::size_t n = bytes.size();
    std::size_t number = 0, i = 0;
    while (i < n) {
        std::size_t end = i;
        while (end < n && p[end] != '\n' && p[end] != '\r') ++end;
        if (!f(++number, bytes.substr(i, end - i))) return;
        i = end;
        if (i < n) i += p[i] == '\r' && i + 1 < n && p[i + 1] == '\n' ? 2 : 1;
    }
}

// The line's kind, and `rest` set to what follows its keyword.
Kind kind_of(std::string_view line, std::string_view& rest) {
    std::size_t start = 0;
    while (start < line.size() && is_space(line[start])) ++start;
    const std::string_view t = line.substr(start);
    if (t.size() < 2 || (t[0] != 'v' && t[0] != 'f')) return Kind::kOther;
    const auto keyword = [&](std::string_view k) {
        return t.size() > k.size() && t.substr(0, k.size()) == k && is_space(t[k.size()]);
    };
    for (Kind k : {Kind::kVertex, Kind::kNormal, Kind::kTexcoord, Kind::kFace}) {
        const std::string_view name = kKindNames[static_cast<std::size_t>(k)];
        if (keyword(name)) {
            rest = t.substr(name.size() + 1);
            return k;
        }
    }
    return Kind::kOther;
}

// The whitespace-separated tokens of `rest`, up to a token that starts a comment ('#').
template <typename F>
void for_each_token(std::string_view rest, F&& f) {
    const char* p = rest.data();
    const std::size_t n = rest.size();
    std::size_t i = 0;
    while (true) {
        while (i < n && is_space(p[i])) ++i;
        if (i == n || p[i] == '#') return;
        std::size_t end = i;
        while (end < n && !is_space(p[end])) ++end;
        f(rest.substr(i, end - i));
        i = end;
    }
}

// A line or token as a message shows it: its first 80 bytes, control bytes as '?'.
std::string shown(std::string_view text) {
    constexpr std::size_t kShown = 80;
    std::string s(text.substr(0, kShown));
    for (char& c : s) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    }
    return text.size() <= kShown ? s : s + "...";
}

[[noreturn]] void refuse_line(std::size_t number, std::string_view line, const std::string& why) {
    throw ObjMeshError(kReads,
                       "line " + std::to_string(number) + " \"" + shown(line) + "\": " + why);
}

// A leading '+' is read by tinyobjloader (and atoi), not by std::from_chars.
std::string_view without_plus(std::string_view t) {
    return t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+' ? t.substr(1) : t;
}

// A v, vn or vt value: the whole token a number, finite, within the coordinate bound.
double coordinate(std::string_view token, std::size_t number, std::string_view line) {
    const std::string_view t = without_plus(token);
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range) {
        refuse_line(number, line, shown(token) + " is out of the range of a double");
    }
    if (ec != std::errc() || end != t.data() + t.size()) {
        refuse_line(number, line, "\"" + shown(token) + "\" is not a number");
    }
    if (!(std::abs(v) <= kMaxAbsCoordinate)) {
        refuse_line(number, line, shown(token) + " is not a finite number with |x| <= " + kBound);
    }
    return v;
}

// What the scan found: the count of each kind of line, and the largest positive index of each
// kind with its line (a face may name a vertex defined further down).
struct Scan {
    std::array<std::int64_t, 5> count{};
    struct Farthest {
        std::int64_t index = 0;
        std::size_t number = 0;
        std::string_view line;  // in the file's bytes
    };
    std::array<Farthest, 5> farthest{};
    std::size_t triangles = 0;
};

// tinyobjloader's words for an index out of range, so that its messages and the scan's agree.
const char* out_of_bounds(Kind k) {
    return k == Kind::kVertex   ? "Vertex indices out of bounds"
           : k == Kind::kNormal ? "Vertex normal indices out of bounds"
                                : "Vertex texcoord indices out of bounds";
}

// One index of a face corner (the v, vt or vn of "i/j/k"): an integer that fits in 32 bits (as
// tinyobjloader's int; its atoi would wrap), not 0, a negative one naming a line before this.
void face_index(std::string_view part, Kind k, Scan& scan, std::size_t number,
                std::string_view line) {
    const std::string_view t = without_plus(part);
    std::int64_t i = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), i);
    if (ec != std::errc() || end != t.data() + t.size() ||
        i < std::numeric_limits<std::int32_t>::min() ||
        i > std::numeric_limits<std::int32_t>::max()) {
        refuse_line(number, line,
                    "\"" + shown(part) + "\" is not an index (an integer that fits in 32 bits)");
    }
    const std::int64_t before = scan.count[static_cast<std::size_t>(k)];
    if (i == 0) refuse_line(number, line, "index 0 (OBJ indices start at 1)");
    if (i < 0 && before + i < 0) {
        refuse_line(number, line,
                    std::string(out_of_bounds(k)) + " (" + std::to_string(i) + ", with " +
                        std::to_string(before) + " " + kKindNames[static_cast<std::size_t>(k)] +
                        " lines before it)");
    }
    auto& far = scan.farthest[static_cast<std::size_t>(k)];
    if (i > far.index) far = {i, number, line};
}

void scan_face(std::string_view rest, Scan& scan, std::size_t number, std::string_view line,
               std::size_t max_triangles) {
    std::size_t corners = 0;
    for_each_token(rest, [&](std::string_view corner) {
        ++corners;
        std::array<std::string_view, 3> parts;
        std::size_t n = 0;
        for (std::size_t i = 0;; ++n) {
            const std::size_t slash = corner.find('/', i);
            if (n == 3)
                refuse_line(number, line, "\"" + shown(corner) + "\" has more than 3 indices");
            parts[n] = corner.substr(i, slash == std::string_view::npos ? slash : slash - i);
            if (slash == std::string_view::npos) {
                ++n;
                break;
            }
            i = slash + 1;
        }
        const bool vt_empty_ok = n == 3;  // i//k
        for (std::size_t p = 0; p < n; ++p) {
            if (parts[p].empty() && (p != 1 || !vt_empty_ok)) {
                refuse_line(number, line, "\"" + shown(corner) + "\" is not i, i/j, i//k or i/j/k");
            }
        }
        face_index(parts[0], Kind::kVertex, scan, number, line);
        if (n >= 2 && !parts[1].empty()) face_index(parts[1], Kind::kTexcoord, scan, number, line);
        if (n == 3) face_index(parts[2], Kind::kNormal, scan, number, line);
    });
    if (corners < 3) {
        refuse_line(number, line, "a face of " + std::to_string(corners) + " corners (at least 3)");
    }
    if (corners > kMaxObjPolygonVertices) {
        refuse_line(number, line,
                    "a polygon of " + std::to_string(corners) + " corners, more than " +
                        std::to_string(kMaxObjPolygonVertices) +
                        " (tinyobjloader's ear clipping is quadratic in them)");
    }
    scan.triangles += corners - 2;
    if (scan.triangles > max_triangles) {
        throw ObjMeshError(
            "a mesh of at most " + std::to_string(max_triangles) + " triangles",
            "line " + std::to_string(number) + " makes triangle " + std::to_string(scan.triangles));
    }
}

// Every line tinyobjloader reads leniently, checked as obj_mesh.h lists.
Scan scan_obj(std::string_view bytes, std::size_t max_triangles) {
    Scan scan;
    for_each_line(bytes, [&](std::size_t number, std::string_view line) {
        if (line.find('\0') != std::string_view::npos) {
            refuse_line(number, line, "a NUL byte (an OBJ file is text)");
        }
        std::string_view rest;
        const Kind k = kind_of(line, rest);
        if (k == Kind::kOther) return true;
        if (k == Kind::kFace) {
            scan_face(rest, scan, number, line, max_triangles);
            return true;
        }
        std::array<double, 3> first{};
        std::size_t n = 0;
        for_each_token(rest, [&](std::string_view token) {
            const double v = coordinate(token, number, line);
            if (n < 3) first[n] = v;
            ++n;
        });
        const bool counted = k == Kind::kVertex   ? n == 3 || n == 4 || n == 6
                             : k == Kind::kNormal ? n == 3
                                                  : n >= 1 && n <= 3;
        if (!counted) {
            refuse_line(number, line,
                        std::to_string(n) + " numbers, expected " +
                            (k == Kind::kVertex   ? "x y z, then optionally w or r g b"
                             : k == Kind::kNormal ? "x y z"
                                                  : "u, v, w (1 to 3)"));
        }
        if (k == Kind::kNormal && float(first[0]) == 0 && float(first[1]) == 0 &&
            float(first[2]) == 0) {
            refuse_line(number, line, "a zero normal");
        }
        ++scan.count[static_cast<std::size_t>(k)];
        return true;
    });
    for (Kind k : {Kind::kVertex, Kind::kTexcoord, Kind::kNormal}) {
        const auto& far = scan.farthest[static_cast<std::size_t>(k)];
        const std::int64_t total = scan.count[static_cast<std::size_t>(k)];
        if (far.index > total) {
            refuse_line(far.number, far.line,
                        std::string(out_of_bounds(k)) + " (" + std::to_string(far.index) +
                            ", with " + std::to_string(total) + " " +
                            kKindNames[static_cast<std::size_t>(k)] + " lines in the file)");
        }
    }
    return scan;
}

// The values tinyobjloader stored (float, from its own parser) within the same bounds; a
// refusal names the line of the `index`th value of its kind.
void check_stored(std::string_view bytes, const std::vector<tinyobj::real_t>& values,
                  std::size_t per_line, Kind k) {
    for (std::size_t i = 0; i < values.size(); i += per_line) {
        bool ok = true, zero = true;
        for (std::size_t c = 0; c < per_line && i + c < values.size(); ++c) {
            ok &= std::abs(double(values[i + c])) <= kMaxAbsCoordinate;
            zero &= values[i + c] == 0;
        }
        if (ok && !(k == Kind::kNormal && zero)) continue;
        std::size_t seen = 0;
        for_each_line(bytes, [&](std::size_t number, std::string_view line) {
            std::string_view rest;
            if (kind_of(line, rest) != k || seen++ != i / per_line) return true;
            refuse_line(number, line,
                        std::string("tinyobjloader reads it as ") +
                            (ok ? "a zero normal"
                                : "a value that is not finite with |x| <= " + std::string(kBound)));
        });
        throw ObjMeshError(kReads, std::string(kKindNames[static_cast<std::size_t>(k)]) + " line " +
                                       std::to_string(i / per_line + 1) +
                                       " is out of bounds as tinyobjloader reads it");
    }
}

// A read-only stream buffer over bytes already in memory: tinyobjloader reads the mapped file
// where it is (a std::stringbuf would copy it first). The stream only reads: the get area is
// never written through.
class BytesBuffer : public std::streambuf {
  public:
    explicit BytesBuffer(std::string_view bytes) {
        char* begin = const_cast<char*>(bytes.data());
        setg(begin, begin, begin + bytes.size());
    }
};

}  // namespace

TriangleMesh parse_obj_mesh(std::string_view bytes, std::size_t max_triangles) {
    scan_obj(bytes, max_triangles);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warning, error;
    BytesBuffer buffer(bytes);
    std::istream in(&buffer);
    // No material reader: mtllib lines are skipped, materials come from the scene.
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &in, nullptr,
                          /*triangulate=*/true, /*default_vcols_fallback=*/false)) {
        throw ObjMeshError("a valid OBJ file", error);
    }
    // tinyobjloader skips faces it cannot read (bad indices, fewer than 3 vertices) with a
    // warning: a mesh must be read whole or not at all. Missing materials do not matter here.
    std::istringstream warnings(warning);
    for (std::string line; std::getline(warnings, line);) {
        if (!line.empty() && line.find("aterial") == std::string::npos) {
            throw ObjMeshError("an OBJ file tinyobjloader reads without warnings", line);
        }
    }
    check_stored(bytes, attrib.vertices, 3, Kind::kVertex);
    check_stored(bytes, attrib.normals, 3, Kind::kNormal);
    check_stored(bytes, attrib.texcoords, 2, Kind::kTexcoord);
    TriangleMesh mesh;
    // Each distinct (vertex, normal) pair of the file becomes one vertex, numbered in the order
    // the faces first use it. Keyed as one 64-bit integer in a hash map sized for the corners;
    // where every corner's normal is absent or has its vertex's index (the usual layout of OBJ
    // writers), the pair is its vertex, and a table indexed by the vertex replaces the map.
    std::size_t corners = 0;
    for (const auto& shape : shapes) corners += shape.mesh.indices.size();
    mesh.triangles.reserve(corners / 3);
    bool any_normals = false, paired = true;
    for (const auto& shape : shapes) {
        for (const auto& idx : shape.mesh.indices) {
            any_normals |= idx.normal_index >= 0;
            paired &= idx.normal_index < 0 || idx.normal_index == idx.vertex_index;
        }
    }
    constexpr std::uint32_t kUnused = 0xffffffffu;
    std::vector<std::uint32_t> vertex_index(paired ? attrib.vertices.size() / 3 : 0, kUnused);
    std::unordered_map<std::uint64_t, std::uint32_t> corner_index;
    if (!paired) corner_index.reserve(corners);
    for (const auto& shape : shapes) {
        const auto& ix = shape.mesh.indices;
        for (std::size_t f = 0; f + 2 < ix.size(); f += 3) {
            std::array<std::uint32_t, 3> tri{};
            for (std::size_t k = 0; k < 3; ++k) {
                const auto& c = ix[f + k];
                if (c.vertex_index < 0 ||
                    static_cast<std::size_t>(c.vertex_index) * 3 + 2 >= attrib.vertices.size()) {
                    throw ObjMeshError("an OBJ file with valid vertex indices", "");
                }
                const int normal = any_normals ? c.normal_index : -1;
                if (any_normals && (normal < 0 || static_cast<std::size_t>(normal) * 3 + 2 >=
                                                      attrib.normals.size())) {
                    throw ObjMeshError("an OBJ file with a normal on every vertex or on none", "");
                }
                const auto next = static_cast<std::uint32_t>(mesh.positions.size());
                std::uint32_t* id = nullptr;
                bool inserted = false;
                if (paired) {
                    id = &vertex_index[static_cast<std::size_t>(c.vertex_index)];
                    inserted = *id == kUnused;
                    if (inserted) *id = next;
                } else {
                    const std::uint64_t key = static_cast<std::uint64_t>(c.vertex_index) << 32 |
                                              static_cast<std::uint32_t>(normal);
                    auto [it, fresh] = corner_index.try_emplace(key, next);
                    id = &it->second;
                    inserted = fresh;
                }
                if (inserted) {
                    const auto v = static_cast<std::size_t>(c.vertex_index) * 3;
                    mesh.positions.push_back(
                        {attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]});
                    if (any_normals) {
                        const auto q = static_cast<std::size_t>(normal) * 3;
                        mesh.normals.push_back(
                            {attrib.normals[q], attrib.normals[q + 1], attrib.normals[q + 2]});
                    }
                }
                tri[k] = *id;
            }
            mesh.triangles.push_back(tri);
            if (mesh.triangles.size() > max_triangles) {
                throw ObjMeshError(
                    "a mesh of at most " + std::to_string(max_triangles) + " triangles", "");
            }
        }
    }
    if (mesh.triangles.empty()) throw ObjMeshError("an OBJ file with at least one face", "");
    return mesh;
}

}  // namespace cc
