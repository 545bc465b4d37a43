// Binary glTF meshes (scene/glb_mesh.h): what is written reads back exactly, and each case the
// reader does not take is refused with its reason. Files are made with tinygltf itself: one
// written by glb_mesh_bytes, then edited as a tinygltf::Model and written again.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "scene/glb_mesh.h"

namespace cc {
namespace {

constexpr std::size_t kMany = 1000;

TriangleMesh quad(bool smooth) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0.25}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    if (smooth) m.normals = {{0, 0, 1}, {0, 0.6, 0.8}, {0.6, 0, 0.8}, {0, -0.6, 0.8}};
    return m;
}

// The file of `quad(smooth)` with `edit` applied to its model.
std::string edited(bool smooth, const std::function<void(tinygltf::Model&)>& edit) {
    const std::string bytes = glb_mesh_bytes(quad(smooth));
    tinygltf::TinyGLTF gltf;
    tinygltf::Model model;
    std::string err, warn;
    EXPECT_TRUE(gltf.LoadBinaryFromMemory(&model, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned int>(bytes.size())))
        << err;
    edit(model);
    std::ostringstream out;
    EXPECT_TRUE(gltf.WriteGltfSceneToStream(&model, out, false, true));
    return std::move(out).str();
}

void expect_refused_with(const std::string& bytes, std::size_t max_triangles,
                         const std::string& reason) {
    try {
        parse_glb_mesh(bytes, max_triangles);
        ADD_FAILURE() << "accepted; expected a refusal with: " << reason;
    } catch (const GlbMeshError& e) {
        EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
}

void expect_refused(const std::string& bytes, const std::string& reason) {
    expect_refused_with(bytes, kMany, reason);
}

TEST(GlbMesh, WrittenMeshReadsBackExactly) {
    for (bool smooth : {false, true}) {
        const TriangleMesh m = quad(smooth);
        const TriangleMesh back = parse_glb_mesh(glb_mesh_bytes(m), kMany);
        EXPECT_EQ(back.triangles, m.triangles);
        ASSERT_EQ(back.positions.size(), m.positions.size());
        ASSERT_EQ(back.normals.size(), m.normals.size());
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            // The values are floats already: widened back, they are equal.
            EXPECT_EQ(back.positions[i].x, float(m.positions[i].x));
            EXPECT_EQ(back.positions[i].y, float(m.positions[i].y));
            EXPECT_EQ(back.positions[i].z, float(m.positions[i].z));
        }
        for (std::size_t i = 0; i < m.normals.size(); ++i) {
            EXPECT_EQ(back.normals[i].y, float(m.normals[i].y));
        }
    }
}

TEST(GlbMesh, PrimitivesMergeAndUnindexedVerticesGoThreeByThree) {
    // A second primitive: the first's POSITION again, without indices (vertices 0 1 2, then 3
    // alone, so the count must be a multiple of 3: use 3 of them through a new accessor).
    const std::string bytes = edited(false, [](tinygltf::Model& model) {
        tinygltf::Accessor three = model.accessors[0];
        three.count = 3;
        model.accessors.push_back(three);
        tinygltf::Primitive p;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        p.attributes["POSITION"] = static_cast<int>(model.accessors.size() - 1);
        model.meshes[0].primitives.push_back(p);
    });
    const TriangleMesh m = parse_glb_mesh(bytes, kMany);
    ASSERT_EQ(m.positions.size(), 7u);
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_EQ(m.triangles[2], (std::array<std::uint32_t, 3>{4, 5, 6}));
    EXPECT_EQ(m.positions[6].z, 0.5);
}

TEST(GlbMesh, RefusesWhatItDoesNotRead) {
    expect_refused("glTF not really", "tinygltf cannot read it");
    expect_refused(edited(false,
                          [](auto& m) {
                              m.nodes[0].translation = {0, 1, 0};
                          }),
                   "node 0 carries a transform");
    expect_refused(edited(false,
                          [](auto& m) {
                              m.nodes.push_back(m.nodes[0]);
                              m.scenes[0].nodes.push_back(1);
                          }),
                   "mesh 0 is used by more than one node");
    expect_refused(edited(false, [](auto& m) { m.meshes[0].primitives[0].mode = 1; }),
                   "mesh 0 primitive 0 does not draw triangles");
    expect_refused(
        edited(false, [](auto& m) { m.extensionsRequired = {"KHR_draco_mesh_compression"}; }),
        "requires extension KHR_draco_mesh_compression");
    expect_refused(edited(false,
                          [](auto& m) {
                              m.meshes[0].primitives[0].targets.push_back(
                                  {{"POSITION", m.meshes[0].primitives[0].attributes["POSITION"]}});
                          }),
                   "has morph targets");
    expect_refused(edited(false,
                          [](auto& m) {
                              m.accessors[0].componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
                          }),
                   "POSITION is not a float VEC3 accessor");
    expect_refused(edited(false, [](auto& m) { m.accessors[0].count = 100; }),
                   "POSITION does not lie inside its buffer");
    expect_refused(edited(false,
                          [](auto& m) {
                              // The quad's last index (3) read against a POSITION of 3.
                              m.accessors[0].count = 3;
                          }),
                   "index 3 is not below its 3 vertices");
    expect_refused(edited(false, [](auto& m) { m.accessors.back().count = 5; }),
                   "not a multiple of 3");
    // A second primitive with normals after one without.
    expect_refused(edited(false,
                          [](auto& m) {
                              tinygltf::Primitive p = m.meshes[0].primitives[0];
                              p.attributes["NORMAL"] = p.attributes["POSITION"];
                              m.meshes[0].primitives.push_back(p);
                          }),
                   "mesh 0 primitive 1 has NORMAL, unlike the primitives before it");
    expect_refused(edited(false,
                          [](auto& m) {
                              m.meshes.clear();
                              m.nodes.clear();
                              m.scenes.clear();
                              m.defaultScene = -1;
                          }),
                   "it has no triangle");
    EXPECT_THROW(parse_glb_mesh(glb_mesh_bytes(quad(false)), 1), GlbMeshError);
}

// The file of `quad(false)` with its JSON chunk edited as JSON: a GLB is a 12-byte header, a
// JSON chunk and a BIN chunk, each chunk an 8-byte length and type before its bytes.
std::string with_json(const std::function<void(nlohmann::json&)>& edit) {
    const std::string bytes = glb_mesh_bytes(quad(false));
    std::uint32_t json_length = 0;
    std::memcpy(&json_length, bytes.data() + 12, 4);
    nlohmann::json doc = nlohmann::json::parse(bytes.substr(20, json_length));
    edit(doc);
    std::string text = doc.dump();
    text.resize((text.size() + 3) / 4 * 4, ' ');
    const std::string bin = bytes.substr(20 + json_length);
    const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<char*>(&v), 4); };
    return bytes.substr(0, 8) + u32(std::uint32_t(12 + 8 + text.size() + bin.size())) +
           u32(std::uint32_t(text.size())) + bytes.substr(16, 4) + text + bin;
}

TEST(GlbMesh, EditedJsonChunkStillReads) {
    EXPECT_EQ(parse_glb_mesh(with_json([](nlohmann::json&) {}), kMany).triangles.size(), 2u);
}

// A buffer that names a file is not read: tinygltf asks the loader's callbacks, which refuse;
// an embedded (data URI) buffer is read by tinygltf and then refused.
TEST(GlbMesh, RefusesABufferOutsideTheFile) {
    expect_refused(with_json([](nlohmann::json& doc) {
                       doc["buffers"].push_back({{"uri", "/etc/passwd"}, {"byteLength", 4}});
                   }),
                   "a buffer refers to /etc/passwd; only the file's own binary chunk is read");
    expect_refused(
        with_json([](nlohmann::json& doc) {
            doc["buffers"].push_back(
                {{"uri", "data:application/octet-stream;base64,AAAAAA=="}, {"byteLength", 4}});
        }),
        "buffer 1 refers to a URI");
}

// The bounds checked before anything is allocated: 3 vertices per triangle of the limit, and
// one accessor element read per byte of the file (primitives that repeat one another's data
// are the only way past it), and an accessor count that would wrap the span computed from it.
TEST(GlbMesh, VerticesAndElementsReadAreBounded) {
    const std::string one_triangle = edited(false, [](auto& m) { m.accessors.back().count = 3; });
    EXPECT_EQ(parse_glb_mesh(one_triangle, 2).triangles.size(), 1u);
    expect_refused_with(one_triangle, 1, "it has 4 vertices, more than 3 (3 per triangle");

    TriangleMesh strip;
    for (int i = 0; i < 999; ++i) strip.positions.push_back({double(i), double(i % 2), 0});
    for (std::uint32_t i = 0; i + 2 < 999; i += 3) strip.triangles.push_back({i, i + 1, i + 2});
    tinygltf::Model model;
    const std::string bytes = glb_mesh_bytes(strip);
    tinygltf::TinyGLTF gltf;
    std::string err, warn;
    ASSERT_TRUE(gltf.LoadBinaryFromMemory(&model, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned int>(bytes.size())));
    tinygltf::Primitive unindexed;
    unindexed.mode = TINYGLTF_MODE_TRIANGLES;
    unindexed.attributes["POSITION"] = 0;
    model.meshes[0].primitives.assign(100, unindexed);
    std::ostringstream out;
    ASSERT_TRUE(gltf.WriteGltfSceneToStream(&model, out, false, true));
    const std::string repeated = std::move(out).str();
    expect_refused_with(repeated, 1 << 20,
                        "it reads 100899 accessor elements (each primitive's indices, or its "
                        "vertices without them, and each POSITION and NORMAL accessor once), more "
                        "than its ");
    model.meshes[0].primitives.resize(2);
    std::ostringstream two;
    ASSERT_TRUE(gltf.WriteGltfSceneToStream(&model, two, false, true));
    const TriangleMesh shared = parse_glb_mesh(std::move(two).str(), 1 << 20);
    EXPECT_EQ(shared.positions.size(), 999u);
    EXPECT_EQ(shared.triangles.size(), 666u);

    // (2^62 + 1 - 1) * 12 wraps to 0 in 64 bits.
    expect_refused(with_json([](nlohmann::json& doc) {
                       doc["accessors"][0]["count"] = (std::uint64_t{1} << 62) + 1;
                   }),
                   "mesh 0 primitive 0's POSITION does not lie inside its buffer");
}

// Inputs the fuzzer found (tests/fuzz/glb_corpus/regression-*): each is read or refused with a
// GlbMeshError, never another exception.
TEST(GlbMesh, FuzzerRegressionsAreRefused) {
    const std::filesystem::path dir =
        std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "tests" / "fuzz" / "glb_corpus";
    int seen = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().filename().string().rfind("regression-", 0) != 0) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), {});
        EXPECT_THROW(parse_glb_mesh(bytes, kMany), GlbMeshError) << entry.path();
        ++seen;
    }
    EXPECT_GE(seen, 1);
}

}  // namespace
}  // namespace cc
