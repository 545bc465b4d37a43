// Mesh files through the scene loader (scene/obj_mesh.h, scene/glb_mesh.h): values that are not
// finite or beyond kMaxAbsCoordinate, indices that do not fit or name nothing, polygons over the
// corner limit, JSON chunks nested too deep, shared accessors. Each refusal is a SceneError at
// the file's pointer naming the file and the line (OBJ) or the accessor and element (.glb).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "scene/glb_mesh.h"
#include "scene/obj_mesh.h"
#include "scene/scene_loader.h"
#include "tests/harness/temp_dir.h"

namespace cc {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// A folder of its own per test (test::TempDir), removed afterwards.
class MeshDir {
  public:
    fs::path scene() const { return path_ / "scene.json"; }

    // Writes `bytes` as `name` and returns a scene whose one object is that mesh file.
    std::string with_mesh(const std::string& name, const std::string& bytes) const {
        std::ofstream(path_ / name, std::ios::binary) << bytes;
        const json j = {
            {"crosscheck_scene", 1},
            {"image", {{"width", 8}, {"height", 6}}},
            {"camera",
             {{"type", "perspective"},
              {"position", {0, 0, 5}},
              {"look_at", {0, 0, 0}},
              {"up", {0, 1, 0}},
              {"fov_degrees", 50}}},
            {"lights", json::array()},
            {"materials", {{"white", {{"diffuse", {0.8, 0.8, 0.8}}}}}},
            {"objects",
             {{{"name", "m"}, {"type", "mesh"}, {"material", "white"}, {"file", name}}}}};
        return j.dump();
    }

    TriangleMesh load(const std::string& name, const std::string& bytes,
                      const LoadOptions& options = {}) const {
        const Scene s = parse_scene(with_mesh(name, bytes), scene(), options);
        return std::get<TriangleMesh>(s.objects[0].shape);
    }

    // Expects the scene with this mesh file to be refused at /objects/0/file, naming the file
    // and saying `expected`.
    void expect_refused(const std::string& name, const std::string& bytes,
                        const std::string& expected, const LoadOptions& options = {}) const {
        try {
            parse_scene(with_mesh(name, bytes), scene(), options);
            ADD_FAILURE() << "accepted " << name << "; expected: " << expected;
        } catch (const SceneError& e) {
            const std::string what = e.what();
            EXPECT_EQ(e.json_path(), "/objects/0/file") << what;
            EXPECT_NE(what.find((path_ / name).string() + ": "), std::string::npos)
                << "does not name the file: " << what;
            EXPECT_NE(what.find(expected), std::string::npos)
                << "does not say \"" << expected << "\": " << what;
        }
    }

  private:
    test::TempDir dir_;
    fs::path path_ = dir_.path();
};

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(ObjMeshFile, NonFiniteAndOutOfBoundValuesAreRefusedWithTheirLine) {
    MeshDir dir;
    dir.expect_refused("inf.obj", "v 1e309 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                       "line 1 \"v 1e309 0 0\": 1e309 is out of the range of a double");
    dir.expect_refused("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
                       "line 2 \"v nan 0 0\": nan is not a finite number with |x| <= 1e6");
    dir.expect_refused("inftext.obj", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n",
                       "line 2 \"v 1 inf 0\": inf is not a finite number");
    dir.expect_refused("letters.obj", "v 0 0 0\nv a b c\nv 0 1 0\nf 1 2 3\n",
                       "line 2 \"v a b c\": \"a\" is not a number");
    dir.expect_refused("tail.obj", "v 0 0 0\nv 1.5x 0 0\nv 0 1 0\nf 1 2 3\n",
                       "\"1.5x\" is not a number");
    dir.expect_refused("far.obj", "v 0 0 0\nv 1000000.5 0 0\nv 0 1 0\nf 1 2 3\n",
                       "1000000.5 is not a finite number with |x| <= 1e6");
    dir.expect_refused("farneg.obj", "v 0 0 -2e6\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                       "line 1 \"v 0 0 -2e6\": -2e6 is not a finite number");
    dir.expect_refused("short.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                       "line 1 \"v 0 0\": 2 numbers, expected x y z");
    dir.expect_refused("vn.obj", kTriangle + "vn 0 nan 1\nf 1//1 2//1 3//1\n",
                       "line 4 \"vn 0 nan 1\": nan is not a finite number");
    dir.expect_refused("vt.obj", kTriangle + "vt 0.5 1e7\nf 1/1 2/1 3/1\n",
                       "line 4 \"vt 0.5 1e7\": 1e7 is not a finite number");
    // Line numbers as tinyobjloader counts them: "\r\n" and "\r" each end one line.
    dir.expect_refused("crlf.obj", "v 0 0 0\r\nv 1 0 0\rv 0 x 0\r\nf 1 2 3\r\n",
                       "line 3 \"v 0 x 0\": \"x\" is not a number");
    // The bound itself, a leading '+', w and colours, and a trailing comment are read.
    const TriangleMesh m =
        dir.load("edge.obj", "v 1e6 -1e6 0\nv +1 0 0 1\nv 0 1 0 0.5 0.5 0.5 # a colour\nf 1 2 3\n");
    ASSERT_EQ(m.positions.size(), 3u);
    EXPECT_EQ(m.positions[0].x, 1e6);
    EXPECT_EQ(m.positions[0].y, -1e6);
    EXPECT_EQ(m.positions[1].x, 1);
}

TEST(ObjMeshFile, ZeroNormalsAreRefused) {
    MeshDir dir;
    dir.expect_refused("zero.obj", kTriangle + "vn 0 0 0\nf 1//1 2//1 3//1\n",
                       "line 4 \"vn 0 0 0\": a zero normal");
    // Zero as the float tinyobjloader keeps.
    dir.expect_refused("tiny.obj", kTriangle + "vn 1e-50 0 0\nf 1//1 2//1 3//1\n",
                       "line 4 \"vn 1e-50 0 0\": a zero normal");
}

TEST(ObjMeshFile, FaceIndicesFitIn32BitsAndNameALine) {
    MeshDir dir;
    // atoi would wrap 4294967297 to 1.
    dir.expect_refused("wrap.obj", kTriangle + "f 4294967297 2 3\n",
                       "line 4 \"f 4294967297 2 3\": \"4294967297\" is not an index (an integer "
                       "that fits in 32 bits)");
    dir.expect_refused("zero.obj", kTriangle + "f 0 1 2\n", "line 4 \"f 0 1 2\": index 0");
    dir.expect_refused("word.obj", kTriangle + "f 1 two 3\n", "\"two\" is not an index");
    dir.expect_refused("past.obj", kTriangle + "f 1 2 9\n",
                       "line 4 \"f 1 2 9\": Vertex indices out of bounds (9, with 3 v lines in "
                       "the file)");
    dir.expect_refused("before.obj", kTriangle + "f -1 -2 -4\n",
                       "line 4 \"f -1 -2 -4\": Vertex indices out of bounds (-4, with 3 v lines "
                       "before it)");
    dir.expect_refused("normal.obj", kTriangle + "vn 0 0 1\nf 1//1 2//2 3//1\n",
                       "line 5 \"f 1//1 2//2 3//1\": Vertex normal indices out of bounds (2");
    dir.expect_refused("texcoord.obj", kTriangle + "f 1/1 2/1 3/1\n",
                       "Vertex texcoord indices out of bounds (1, with 0 vt lines");
    dir.expect_refused("four.obj", kTriangle + "f 1/1/1/1 2 3\n", "has more than 3 indices");
    dir.expect_refused("slash.obj", kTriangle + "f 1/ 2 3\n",
                       "\"1/\" is not i, i/j, i//k or i/j/k");
    dir.expect_refused("two.obj", kTriangle + "f 1 2\n", "a face of 2 corners (at least 3)");
    // A face may name vertices defined after it, and relative indices count the lines before.
    const TriangleMesh m = dir.load("forward.obj", "f 1 2 3\n" + kTriangle + "f -3 -1 -2\n");
    EXPECT_EQ(m.triangles.size(), 2u);
}

TEST(ObjMeshFile, TheTriangleLimitIsCheckedBeforeReading) {
    MeshDir dir;
    LoadOptions one;
    one.max_triangles = 1;
    dir.expect_refused("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
                       "a mesh of at most 1 triangles", one);
}

// A polygon of 100 000 corners took tinyobjloader 30 s to triangulate; it is refused at once,
// and one at the limit is read. "At once" is the process's processor time (std::clock), which
// another program's load on the machine does not lengthen: 0.4 s for the whole test under the
// sanitizers.
TEST(ObjMeshFile, PolygonsOverTheCornerLimitAreRefused) {
    const auto polygon = [](std::size_t n) {
        std::string text, face = "f";
        for (std::size_t i = 0; i < n; ++i) {
            const double a = 2 * 3.141592653589793 * double(i) / double(n);
            text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
            face += " " + std::to_string(i + 1);
        }
        return text + face + "\n";
    };
    MeshDir dir;
    const std::clock_t start = std::clock();
    dir.expect_refused("big.obj", polygon(100000),
                       "line 100001 \"f 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 "
                       "23 24 25 26 27 28 29 ...\": a polygon of 100000 corners, more than 256");
    EXPECT_LT(double(std::clock() - start) / CLOCKS_PER_SEC, 1.0);
    EXPECT_EQ(dir.load("limit.obj", polygon(kMaxObjPolygonVertices)).triangles.size(),
              kMaxObjPolygonVertices - 2);
}

// Quads split along the shorter diagonal, as tinyobjloader splits them (the vertices then
// numbered in the order the triangles first use them).
TEST(ObjMeshFile, QuadsTriangulateAsTinyobjloaderDoes) {
    MeshDir dir;
    // |v2 - v0| < |v3 - v1|: [0, 1, 2], [0, 2, 3].
    const TriangleMesh a = dir.load("a.obj", "v 0 0 0\nv 2 0 0\nv 1.5 1 0\nv 0 1 0\nf 1 2 3 4\n");
    EXPECT_EQ(a.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(a.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
    EXPECT_EQ(a.positions[2], (Vec3{1.5, 1, 0}));
    // Otherwise [0, 1, 3], [1, 2, 3]: v3 is the third vertex used.
    const TriangleMesh b = dir.load("b.obj", "v 0 0 0\nv 1 0 0\nv 3 1 0\nv 0 1 0\nf 1 2 3 4\n");
    EXPECT_EQ(b.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(b.triangles[1], (std::array<std::uint32_t, 3>{1, 3, 2}));
    EXPECT_EQ(b.positions[2], (Vec3{0, 1, 0}));
}

TEST(ObjMeshFile, NulBytesAreRefused) {
    MeshDir dir;
    dir.expect_refused("nul.obj", kTriangle + std::string("f 1 2 3\0 9\n", 11), "line 4 \"f 1 2 3");
}

// ---------------------------------------------------------------------------------------------
// .glb files

TriangleMesh square(bool smooth) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    if (smooth) m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    return m;
}

// glb_mesh_bytes writes positions first, then normals, in its one buffer after the JSON chunk:
// value `component` of element `element` of the accessor at `view` (0 positions, 1 normals).
std::string with_float(std::string bytes, int view, std::size_t element, std::size_t component,
                       float value) {
    std::uint32_t json_length = 0;
    std::memcpy(&json_length, bytes.data() + 12, 4);
    const std::size_t bin = 20 + json_length + 8;
    const std::size_t offset = bin + std::size_t(view) * 4 * 12 + (element * 3 + component) * 4;
    std::memcpy(bytes.data() + offset, &value, sizeof value);
    return bytes;
}

TEST(GlbMeshFile, NonFinitePositionsAndBadNormalsAreRefusedWithTheirElement) {
    MeshDir dir;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    dir.expect_refused("nan.glb", with_float(glb_mesh_bytes(square(false)), 0, 1, 0, nan),
                       "mesh 0 primitive 0's POSITION (accessor 0) element 1 is (nan, 0, 0), "
                       "expected finite coordinates with |x| <= 1e6");
    dir.expect_refused("far.glb", with_float(glb_mesh_bytes(square(false)), 0, 2, 2, -2e6f),
                       "POSITION (accessor 0) element 2 is (1, 1, -2e+06)");
    dir.expect_refused(
        "inf.glb",
        with_float(glb_mesh_bytes(square(true)), 1, 3, 1, std::numeric_limits<float>::infinity()),
        "mesh 0 primitive 0's NORMAL (accessor 1) element 3 is (0, inf, 1), "
        "expected a finite, non-zero normal");
    dir.expect_refused("zero.glb", with_float(glb_mesh_bytes(square(true)), 1, 0, 2, 0.f),
                       "NORMAL (accessor 1) element 0 is (0, 0, 0)");
    EXPECT_EQ(dir.load("edge.glb", with_float(glb_mesh_bytes(square(false)), 0, 1, 0, 1e6f))
                  .positions[1]
                  .x,
              1e6);
}

// The reproducer's shape: a 30 KB JSON chunk nesting "extras" 15 000 deep overflowed the stack
// in tinygltf's parse. Refused before tinygltf reads it, at the byte that opens level 65.
TEST(GlbMeshFile, DeeplyNestedJsonIsRefusedBeforeParsing) {
    const auto nested = [](std::size_t depth, const std::string& inside) {
        std::string bytes = glb_mesh_bytes(square(false));
        std::uint32_t json_length = 0;
        std::memcpy(&json_length, bytes.data() + 12, 4);
        std::string text = bytes.substr(20, json_length);
        while (!text.empty() && text.back() == ' ') text.pop_back();
        text.pop_back();  // the root's '}'
        text += ",\"extras\":" + std::string(depth, '[') + inside + std::string(depth, ']') + "}";
        text.resize((text.size() + 3) / 4 * 4, ' ');
        const std::string bin = bytes.substr(20 + json_length);
        const auto u32 = [](std::size_t v) {
            const auto w = static_cast<std::uint32_t>(v);
            return std::string(reinterpret_cast<const char*>(&w), 4);
        };
        return bytes.substr(0, 8) + u32(20 + text.size() + bin.size()) + u32(text.size()) +
               bytes.substr(16, 4) + text + bin;
    };
    MeshDir dir;
    dir.expect_refused("deep.glb", nested(15000, ""),
                       "its JSON chunk nests deeper than 64 levels (byte offset ");
    // The root object is level 1: 63 arrays inside it are at the limit. Brackets inside strings
    // (escaped quotes included) are not counted.
    EXPECT_EQ(dir.load("limit.glb", nested(63, "\"[[\\\"[{\"")).triangles.size(), 2u);
    dir.expect_refused("over.glb", nested(64, ""), "opens level 65");
}

// 400 primitives over one POSITION accessor: the vertices are read once, and each triangle has
// the positions it had when every primitive copied them.
TEST(GlbMeshFile, PrimitivesSharingAnAccessorShareItsVertices) {
    MeshDir dir;
    const std::string bytes = [] {
        std::string b = glb_mesh_bytes(square(false));
        std::uint32_t json_length = 0;
        std::memcpy(&json_length, b.data() + 12, 4);
        json doc = json::parse(b.substr(20, json_length));
        const json prim = doc["meshes"][0]["primitives"][0];
        for (int i = 1; i < 400; ++i) doc["meshes"][0]["primitives"].push_back(prim);
        std::string text = doc.dump();
        text.resize((text.size() + 3) / 4 * 4, ' ');
        const std::string bin = b.substr(20 + json_length);
        const auto u32 = [](std::size_t v) {
            const auto w = static_cast<std::uint32_t>(v);
            return std::string(reinterpret_cast<const char*>(&w), 4);
        };
        // 400 primitives' JSON is far more bytes than the 2404 elements they read.
        return b.substr(0, 8) + u32(20 + text.size() + bin.size()) + u32(text.size()) +
               b.substr(16, 4) + text + bin;
    }();
    const TriangleMesh m = dir.load("shared.glb", bytes);
    ASSERT_EQ(m.positions.size(), 4u);
    ASSERT_EQ(m.triangles.size(), 800u);
    const TriangleMesh one = square(false);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        for (std::size_t k = 0; k < 3; ++k) {
            EXPECT_EQ(m.positions[m.triangles[t][k]], one.positions[one.triangles[t % 2][k]]);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Every kind of mesh is one model

// An OBJ file and a .glb file of a mesh load into the triangles of the same mesh given inline,
// flat and smooth: the engine and the exporters, which read only the model, cannot tell the
// three apart (docs/coverage.md counts what holds for an inline mesh for the files too).
TEST(MeshKinds, ObjAndGlbFilesLoadTheTrianglesOfTheInlineMesh) {
    MeshDir dir;
    for (const bool smooth : {false, true}) {
        TriangleMesh inline_mesh;
        inline_mesh.positions = {
            {0, 0.5, 0}, {-0.5, -0.25, 0.25}, {0.5, -0.25, 0.25}, {0, -0.25, -0.5}};
        inline_mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
        std::string obj = "v 0 0.5 0\nv -0.5 -0.25 0.25\nv 0.5 -0.25 0.25\nv 0 -0.25 -0.5\n";
        if (smooth) {
            inline_mesh.normals = {{0, 1, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 0, -1}};
            obj +=
                "vn 0 1 0\nvn -1 0 0\nvn 1 0 0\nvn 0 0 -1\n"
                "f 1//1 2//2 3//3\nf 1//1 3//3 4//4\nf 1//1 4//4 2//2\nf 2//2 4//4 3//3\n";
        } else {
            obj += "f 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n";
        }
        json j = json::parse(dir.with_mesh("tetra.obj", obj));
        json& o = j["objects"][0];
        o.erase("file");
        o["positions"] = json::array();
        for (const Vec3& p : inline_mesh.positions) o["positions"].push_back({p.x, p.y, p.z});
        o["triangles"] = inline_mesh.triangles;
        if (smooth) {
            o["normals"] = json::array();
            for (const Vec3& n : inline_mesh.normals) o["normals"].push_back({n.x, n.y, n.z});
        }
        const Scene s = parse_scene(j.dump(), dir.scene());
        const TriangleMesh& given = std::get<TriangleMesh>(s.objects[0].shape);
        EXPECT_EQ(given.source, MeshSource::kInline);
        for (const auto& [name, bytes, source] :
             {std::tuple{"tetra.obj", obj, MeshSource::kObj},
              std::tuple{"tetra.glb", glb_mesh_bytes(inline_mesh), MeshSource::kGlb}}) {
            const TriangleMesh m = dir.load(name, bytes);
            EXPECT_EQ(m.positions, given.positions) << name;
            EXPECT_EQ(m.triangles, given.triangles) << name;
            EXPECT_EQ(m.normals, given.normals) << name;
            EXPECT_EQ(m.source, source) << name;
        }
    }
}

}  // namespace
}  // namespace cc
