// The scene loader's rejections: each names the JSON pointer of the offending value and says
// what was expected. Plus a valid scene with transforms and an OBJ file.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "image/image_io.h"
#include "scene/glb_mesh.h"
#include "scene/scene_loader.h"
#include "scene/scene_writer.h"

namespace cc {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

const char* const kFile = "/nonexistent/scene.json";

// A valid scene exercising every section; each test breaks one thing.
json base_scene() {
    return {
        {"crosscheck_scene", 1},
        {"meta", {{"description", "loader test"}}},
        {"image", {{"width", 8}, {"height", 6}}},
        {"camera",
         {{"type", "perspective"},
          {"position", {0, 1, 5}},
          {"look_at", {0, 0, 0}},
          {"up", {0, 1, 0}},
          {"fov_degrees", 50}}},
        {"ambient_light", {0.1, 0.1, 0.1}},
        {"max_trace_level", 2},
        {"lights",
         {{{"name", "key"},
           {"type", "point"},
           {"position", {3, 4, 3}},
           {"intensity", {1, 1, 1}},
           {"falloff", {{"type", "none"}}},
           {"shadows", true}},
          {{"name", "spot"},
           {"type", "spot"},
           {"position", {0, 5, 0}},
           {"point_at", {0, 0, 0}},
           {"intensity", {1, 1, 1}},
           {"falloff", {{"type", "inverse_square"}}},
           {"profile",
            {{"type", "povray"},
             {"radius_degrees", 10},
             {"falloff_degrees", 20},
             {"tightness", 0}}},
           {"shadows", false}}}},
        {"materials",
         {{"red",
           {{"ambient", {0.8, 0.2, 0.2}},
            {"diffuse", {0.8, 0.2, 0.2}},
            {"highlight",
             {{"model", "phong"},
              {"weight", {0.5, 0.5, 0.5}},
              {"exponent", 40},
              {"times_n_dot_l", false}}}}},
          {"floor", {{"diffuse", {0.5, 0.5, 0.5}}}}}},
        {"objects",
         {{{"name", "ball"},
           {"type", "sphere"},
           {"center", {0, 1, 0}},
           {"radius", 1},
           {"material", "red"}},
          {{"name", "ground"},
           {"type", "plane"},
           {"normal", {0, 1, 0}},
           {"offset", 0},
           {"material", "floor"}},
          {{"name", "tri"},
           {"type", "mesh"},
           {"positions", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
           {"triangles", {{0, 1, 2}}},
           {"material", "floor"}}}},
    };
}

// Parses `text` and expects a SceneError at `pointer` whose message contains `expected`.
void expect_rejected_text(const std::string& text, const std::string& pointer,
                          const std::string& expected, const fs::path& file = kFile) {
    try {
        parse_scene(text, file);
        ADD_FAILURE() << "accepted; expected a rejection at " << pointer;
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.json_path(), pointer == "/" ? "" : pointer) << what;
        EXPECT_EQ(e.file(), file.string());
        const std::string shown = pointer == "/" ? "(document root)" : pointer;
        EXPECT_NE(what.find(file.string() + ": " + shown + ": "), std::string::npos)
            << "message does not name the file and " << pointer << ": " << what;
        EXPECT_NE(what.find(expected), std::string::npos)
            << "message does not say \"" << expected << "\": " << what;
    }
}

void expect_rejected(const json& scene, const std::string& pointer, const std::string& expected,
                     const fs::path& file = kFile) {
    expect_rejected_text(scene.dump(2), pointer, expected, file);
}

TEST(SceneLoaderTest, BaseSceneIsValid) {
    const Scene s = parse_scene(base_scene().dump(), kFile);
    EXPECT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.objects.size(), 3u);
}

TEST(SceneLoaderTest, MalformedJsonReportsLineAndColumn) {
    // The stray token `oops` starts at line 3, column 3.
    expect_rejected_text("{\n  \"crosscheck_scene\": 1,\n  oops }", "/",
                         "malformed JSON at line 3, column 3");
    // A missing closing brace: the end of input at line 2.
    expect_rejected_text("{\n  \"a\": [1, 2]\n", "/", "malformed JSON at line 3");
}

TEST(SceneLoaderTest, UnknownKey) {
    json j = base_scene();
    j["lights"][0]["colour"] = {1, 1, 1};
    expect_rejected(j, "/lights/0/colour", "unknown key \"colour\", expected one of:");
    j = base_scene();
    j["rendering"] = 1;
    expect_rejected(j, "/rendering", "unknown key \"rendering\"");
}

TEST(SceneLoaderTest, MissingKey) {
    json j = base_scene();
    j["camera"].erase("fov_degrees");
    expect_rejected(j, "/camera/fov_degrees", "missing required key \"fov_degrees\"");
    j = base_scene();
    j["lights"][1].erase("shadows");
    expect_rejected(j, "/lights/1/shadows", "missing required key \"shadows\"");
    j = base_scene();
    j.erase("image");
    expect_rejected(j, "/image", "missing required key \"image\"");
}

TEST(SceneLoaderTest, WrongType) {
    json j = base_scene();
    j["lights"][0]["intensity"][2] = "bright";
    expect_rejected(j, "/lights/0/intensity/2", "got \"bright\", expected a finite number");
    j = base_scene();
    j["image"]["width"] = "8";
    expect_rejected(j, "/image/width", "expected an integer in [1, 16384]");
    j = base_scene();
    j["lights"][0]["shadows"] = 1;
    expect_rejected(j, "/lights/0/shadows", "expected true or false");
    j = base_scene();
    j["objects"][0]["center"] = {0, 1};
    expect_rejected(j, "/objects/0/center", "an array of 3 finite numbers");
}

// `text` with the first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

// JSON has no NaN or infinity, but 1e999 overflows a double. Either the JSON parser rejects it
// (a "malformed JSON" SceneError with line and column) or the loader sees a non-finite number (a
// SceneError at its pointer): anything else escaping parse_scene is a bug.
void expect_huge_number_rejected(const std::string& text, const std::string& pointer) {
    try {
        parse_scene(text, kFile);
        ADD_FAILURE() << "a huge number was accepted at " << pointer;
    } catch (const SceneError& e) {
        const std::string what = e.what();
        if (e.json_path().empty()) {
            EXPECT_NE(what.find("malformed JSON at line"), std::string::npos) << what;
        } else {
            EXPECT_EQ(e.json_path(), pointer) << what;
            EXPECT_NE(what.find("a finite number"), std::string::npos) << what;
        }
    } catch (const std::exception& e) {
        ADD_FAILURE() << "parse_scene threw a non-SceneError exception for a huge number at "
                      << pointer << ": " << e.what();
    }
}

TEST(SceneLoaderTest, HugeNumberIsRejected) {
    const std::string text = base_scene().dump();
    expect_huge_number_rejected(replaced(text, "\"fov_degrees\":50", "\"fov_degrees\":1e999"),
                                "/camera/fov_degrees");
    expect_huge_number_rejected(
        replaced(text, "\"ambient_light\":[0.1,0.1,0.1]", "\"ambient_light\":[0.1,0.1,-1e999]"),
        "/ambient_light/2");
    expect_huge_number_rejected(replaced(text, "\"radius\":1", "\"radius\":1e400"),
                                "/objects/0/radius");
}

TEST(SceneLoaderTest, NegativeRadius) {
    json j = base_scene();
    j["objects"][0]["radius"] = -1;
    expect_rejected(j, "/objects/0/radius", "got -1, expected a length in (0, 1e6]");
    j["objects"][0]["radius"] = 0;
    expect_rejected(j, "/objects/0/radius", "expected a length in (0, 1e6]");
}

// Values the engine would turn into rays outside Embree's range (scene/limits.h): refused with
// their pointer, never an abort inside Embree.
TEST(SceneLoaderTest, CoordinatesAndLengthsStayInTheEnginesRange) {
    json j = base_scene();
    j["camera"]["position"][2] = 1.9e18;
    expect_rejected(j, "/camera/position/2", "got 1.9e+18, expected a coordinate in [-1e6, 1e6]");
    j = base_scene();
    j["objects"][0]["radius"] = 2e6;
    expect_rejected(j, "/objects/0/radius", "expected a length in (0, 1e6]");
    j = base_scene();
    j["lights"][0]["position"][0] = -1e7;
    expect_rejected(j, "/lights/0/position/0", "expected a coordinate in [-1e6, 1e6]");
    j = base_scene();
    j["camera"] = {{"type", "orthographic"},
                   {"position", {0, 0, 5}},
                   {"look_at", {0, 0, 0}},
                   {"up", {0, 1, 0}},
                   {"view_width", 1e300}};
    expect_rejected(j, "/camera/view_width", "got 1e+300, expected a length in (0, 1e6]");
    j = base_scene();
    j["objects"][0]["transform"] = json::array({{{"scale", 1e7}}});
    expect_rejected(j, "/objects/0/transform", "the sphere's centre reaches");
    // At the limit itself the scene loads.
    j = base_scene();
    j["lights"][0]["position"][0] = 1e6;
    EXPECT_NO_THROW(scene_from(j));
}

// Colours, intensities and weights are at most 1e6, so that pixels stay finite floats.
TEST(SceneLoaderTest, RadiometricValuesAreBounded) {
    json j = base_scene();
    j["lights"][1]["intensity"][0] = 1e308;
    expect_rejected(j, "/lights/1/intensity/0", "got 1e+308, expected a number in [0, 1e6]");
}

TEST(SceneLoaderTest, FovZeroAndOneHundredEighty) {
    for (const double fov : {0.0, 180.0, -10.0, 200.0}) {
        json j = base_scene();
        j["camera"]["fov_degrees"] = fov;
        expect_rejected(j, "/camera/fov_degrees", "expected a number in (0, 180)");
    }
    json ok = base_scene();
    ok["camera"]["fov_degrees"] = 179.5;
    EXPECT_NO_THROW(parse_scene(ok.dump(), kFile));
}

TEST(SceneLoaderTest, ZeroLengthUp) {
    json j = base_scene();
    j["camera"]["up"] = {0, 0, 0};
    expect_rejected(j, "/camera/up", "expected a non-zero direction vector");
}

TEST(SceneLoaderTest, UpParallelToViewDirection) {
    json j = base_scene();
    j["camera"]["position"] = {0, 5, 0};
    j["camera"]["look_at"] = {0, 0, 0};
    expect_rejected(j, "/camera/up", "a vector not parallel to the viewing direction");
    j["camera"]["up"] = {0, -2, 0};  // anti-parallel too
    expect_rejected(j, "/camera/up", "a vector not parallel to the viewing direction");
}

TEST(SceneLoaderTest, LookAtEqualToPosition) {
    json j = base_scene();
    j["camera"]["look_at"] = j["camera"]["position"];
    expect_rejected(j, "/camera/look_at", "a point different from the position");
}

TEST(SceneLoaderTest, NegativeExponent) {
    json j = base_scene();
    j["materials"]["red"]["highlight"]["exponent"] = -2;
    expect_rejected(j, "/materials/red/highlight/exponent", "got -2, expected a number >= 0");
}

TEST(SceneLoaderTest, ReflectanceAboveOne) {
    json j = base_scene();
    j["materials"]["red"]["diffuse"][1] = 1.5;
    expect_rejected(j, "/materials/red/diffuse/1", "got 1.5, expected a number in [0, 1]");
    j = base_scene();
    j["materials"]["red"]["highlight"]["weight"][0] = -0.1;
    expect_rejected(j, "/materials/red/highlight/weight/0", "expected a number in [0, 1]");
}

TEST(SceneLoaderTest, NegativeLightIntensity) {
    json j = base_scene();
    j["lights"][1]["intensity"][2] = -1;
    expect_rejected(j, "/lights/1/intensity/2", "expected a number in [0, 1e6]");
}

TEST(SceneLoaderTest, UnknownMaterialName) {
    json j = base_scene();
    j["objects"][1]["material"] = "blue";
    expect_rejected(j, "/objects/1/material",
                    "got \"blue\", expected the name of a material (\"floor\", \"red\")");
}

TEST(SceneLoaderTest, DuplicateNames) {
    json j = base_scene();
    j["objects"][2]["name"] = "ball";
    expect_rejected(j, "/objects/2/name", "expected a name not used by another entry");
    j = base_scene();
    j["lights"][1]["name"] = "key";
    expect_rejected(j, "/lights/1/name", "expected a name not used by another entry");
}

TEST(SceneLoaderTest, MirrorWithoutMaxTraceLevel) {
    json j = base_scene();
    j["materials"]["floor"]["mirror"] = {0.3, 0.3, 0.3};
    j.erase("max_trace_level");
    expect_rejected(j, "/max_trace_level", "missing required key \"max_trace_level\"");
    // Without a mirror, the key may be absent.
    j = base_scene();
    j.erase("max_trace_level");
    EXPECT_NO_THROW(parse_scene(j.dump(), kFile));
}

TEST(SceneLoaderTest, MaxTraceLevelOutOfRange) {
    json j = base_scene();
    j["max_trace_level"] = 0;
    expect_rejected(j, "/max_trace_level", "expected an integer in [1, 256]");
}

// meta.references names the renderers a scene is compared with: required with a tolerance,
// each a known renderer, none twice; never without a tolerance.
TEST(SceneLoaderTest, MetaReferences) {
    const json tolerance = {
        {"fail_steps", 2}, {"fail_percent", 0.1}, {"hard_fail", 1e-3}, {"reason", "exact"}};
    json j = base_scene();
    j["meta"]["tolerance"] = tolerance;
    expect_rejected(j, "/meta/references", "missing required key \"references\"");
    j["meta"]["references"] = {"povray", "blender"};
    EXPECT_EQ(parse_scene(j.dump(), kFile).meta.references,
              (std::vector<std::string>{"povray", "blender"}));
    j["meta"]["references"] = json::array();
    expect_rejected(j, "/meta/references", "at least 1");
    j["meta"]["references"] = {"povray", "mitsuba"};
    expect_rejected(j, "/meta/references/1", "the name of a reference renderer");
    j["meta"]["references"] = {"blender", "blender"};
    expect_rejected(j, "/meta/references/1", "a renderer not listed before");
    j["meta"].erase("tolerance");
    expect_rejected(j, "/meta/tolerance", "missing required key \"tolerance\"");
    EXPECT_TRUE(parse_scene(base_scene().dump(), kFile).meta.references.empty());
}

TEST(SceneLoaderTest, AmbientWithoutAmbientLight) {
    json j = base_scene();
    j.erase("ambient_light");
    expect_rejected(j, "/materials/red/ambient", "no \"ambient_light\"");
}

TEST(SceneLoaderTest, SpotRadiusGreaterThanFalloff) {
    json j = base_scene();
    j["lights"][1]["profile"]["radius_degrees"] = 30;
    expect_rejected(j, "/lights/1/profile/radius_degrees",
                    "got 30, expected a number in [0, falloff_degrees]");
}

TEST(SceneLoaderTest, SpotPointAtEqualToPosition) {
    json j = base_scene();
    j["lights"][1]["point_at"] = j["lights"][1]["position"];
    expect_rejected(j, "/lights/1/point_at", "a point different from the position");
}

TEST(SceneLoaderTest, NonUniformScaleOnASphere) {
    json j = base_scene();
    j["objects"][0]["transform"] = {{{"scale", {1, 2, 1}}}};
    expect_rejected(j, "/objects/0/transform", "uniform scales only");
    // A uniform scale after a rotation is fine.
    j["objects"][0]["transform"] = {{{"rotate", {{"axis", {1, 1, 0}}, {"degrees", 33}}}},
                                    {{"scale", 2}}};
    EXPECT_NO_THROW(parse_scene(j.dump(), kFile));
}

TEST(SceneLoaderTest, SingularOrMalformedTransform) {
    json j = base_scene();
    j["objects"][2]["transform"] = {{{"scale", {1, 0, 1}}}};
    expect_rejected(j, "/objects/2/transform/0/scale", "non-zero scale factors");
    j["objects"][2]["transform"] = {{{"scale", 2}, {"translate", {1, 0, 0}}}};
    expect_rejected(j, "/objects/2/transform/0", "exactly one of");
}

TEST(SceneLoaderTest, BadTriangleIndex) {
    json j = base_scene();
    j["objects"][2]["triangles"] = {{0, 1, 3}};
    expect_rejected(j, "/objects/2/triangles/0/2", "got 3, expected an integer in [0, 2]");
    j["objects"][2]["triangles"] = {{0, -1, 2}};
    expect_rejected(j, "/objects/2/triangles/0/1", "expected an integer in [0, 2]");
    j["objects"][2]["triangles"] = {{0, 1}};
    expect_rejected(j, "/objects/2/triangles/0", "3 vertex indices");
}

TEST(SceneLoaderTest, NormalsCountMismatch) {
    json j = base_scene();
    j["objects"][2]["normals"] = {{0, 0, 1}};
    expect_rejected(j, "/objects/2/normals", "one normal per position (3)");
}

TEST(SceneLoaderTest, WrongFormatVersion) {
    json j = base_scene();
    j["crosscheck_scene"] = 5;
    expect_rejected(j, "/crosscheck_scene", "scene format version 1, 2, 3 or 4");
    j["crosscheck_scene"] = 0;
    expect_rejected(j, "/crosscheck_scene", "scene format version 1, 2, 3 or 4");
}

TEST(SceneLoaderTest, MaterialWithoutTerms) {
    json j = base_scene();
    j["materials"]["floor"] = json::object();
    expect_rejected(j, "/materials/floor",
                    "at least one of: ambient, diffuse, highlight, glossy, mirror");
}

TEST(SceneLoaderTest, PointerTokensAreEscaped) {
    // RFC 6901: '/' is written ~1 and '~' is written ~0.
    json j = base_scene();
    j["materials"]["a/b~c"] = {{"diffuse", {2, 0, 0}}};
    expect_rejected(j, "/materials/a~1b~0c/diffuse/0", "expected a number in [0, 1]");
}

TEST(SceneLoaderTest, UnknownEnumValues) {
    json j = base_scene();
    j["camera"]["type"] = "fisheye";
    expect_rejected(j, "/camera/type", "expected \"perspective\" or \"orthographic\"");
    j = base_scene();
    j["lights"][0]["type"] = "laser";
    expect_rejected(j, "/lights/0/type",
                    "\"point\", \"spot\", \"directional\", \"grid_area\", \"rect_area\" or "
                    "\"light_field\"");
    j = base_scene();
    j["materials"]["red"]["highlight"]["model"] = "cook_torrance";
    expect_rejected(j, "/materials/red/highlight/model", "\"phong\" or \"blinn_phong\"");
    j = base_scene();
    j["lights"][0]["falloff"] = {{"type", "linear"}};
    expect_rejected(j, "/lights/0/falloff/type", "\"none\", \"inverse_square\" or \"povray_fade\"");
}

TEST(SceneLoaderTest, FadeDistanceMustBePositive) {
    json j = base_scene();
    j["lights"][0]["falloff"] = {{"type", "povray_fade"}, {"distance", 0}, {"power", 2}};
    expect_rejected(j, "/lights/0/falloff/distance", "expected a length in (0, 1e6]");
}

TEST(SceneLoaderTest, NoObjects) {
    json j = base_scene();
    j["objects"] = json::array();
    expect_rejected(j, "/objects", "an array of at least 1 element(s)");
}

// ---------------------------------------------------------------------------------------------
// Mesh files: a scene in <tmp>/scenes, with meshes beside it or elsewhere.

class TempDir {
  public:
    TempDir() {
        path_ =
            fs::temp_directory_path() / ("crosscheck_loader_test_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(counter_++));
        fs::remove_all(path_);
        fs::create_directories(path_ / "scenes");
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const fs::path& path() const { return path_; }
    fs::path scene_dir() const { return path_ / "scenes"; }

    static void write(const fs::path& file, const std::string& text) {
        std::ofstream out(file, std::ios::binary);
        out << text;
        ASSERT_TRUE(out.good()) << file;
    }

  private:
    fs::path path_;
    static inline int counter_ = 0;
};

const char* const kTriangleObj =
    "# one triangle with a normal per vertex\n"
    "v 0 0 0\n"
    "v 1 0 0\n"
    "v 0 1 0\n"
    "vn 1 0 0\n"
    "f 1//1 2//1 3//1\n";

json with_obj_mesh(const std::string& file) {
    json j = base_scene();
    j["objects"][2] = {{"name", "tri"}, {"type", "mesh"}, {"file", file}, {"material", "floor"}};
    return j;
}

TEST(SceneLoaderTest, ObjPathOutsideTheSceneFolder) {
    TempDir tmp;
    TempDir::write(tmp.path() / "outside.obj", kTriangleObj);
    const fs::path scene = tmp.scene_dir() / "scene.json";
    expect_rejected(with_obj_mesh("../outside.obj"), "/objects/2/file",
                    "expected a path inside the scene's folder", scene);
    expect_rejected(with_obj_mesh((tmp.path() / "outside.obj").string()), "/objects/2/file",
                    "expected a path inside the scene's folder", scene);
    // Allowed on request.
    LoadOptions allow;
    allow.allow_paths_outside_scene_dir = true;
    const Scene s = parse_scene(with_obj_mesh("../outside.obj").dump(), scene, allow);
    ASSERT_TRUE(std::holds_alternative<TriangleMesh>(s.objects[2].shape));
}

TEST(SceneLoaderTest, MissingObjFile) {
    TempDir tmp;
    expect_rejected(with_obj_mesh("missing.obj"), "/objects/2/file",
                    "expected a readable OBJ file (cannot read", tmp.scene_dir() / "scene.json");
}

TEST(SceneLoaderTest, ObjFileWithoutFaces) {
    TempDir tmp;
    TempDir::write(tmp.scene_dir() / "empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expect_rejected(with_obj_mesh("empty.obj"), "/objects/2/file",
                    "an OBJ file with at least one face", tmp.scene_dir() / "scene.json");
}

TEST(SceneLoaderTest, FileAndInlineArraysAreExclusive) {
    TempDir tmp;
    TempDir::write(tmp.scene_dir() / "tri.obj", kTriangleObj);
    json j = with_obj_mesh("tri.obj");
    j["objects"][2]["triangles"] = {{0, 1, 2}};
    expect_rejected(j, "/objects/2/triangles", "exclusive", tmp.scene_dir() / "scene.json");
}

void expect_vec_near(const Vec3& got, const Vec3& want, double eps = 1e-12) {
    EXPECT_NEAR(got.x, want.x, eps);
    EXPECT_NEAR(got.y, want.y, eps);
    EXPECT_NEAR(got.z, want.z, eps);
}

// Each distinct (vertex, normal) pair becomes one vertex, numbered in the order the faces first
// use it: whether every normal has its vertex's index (a table by vertex) or not (a hash map).
TEST(SceneLoaderTest, ObjCornersAreNumberedInFirstUse) {
    TempDir tmp;
    const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
    TempDir::write(tmp.scene_dir() / "paired.obj", vertices +
                                                       "vn 0 0 1\nvn 0 0 2\nvn 0 0 3\nvn 0 0 4\n" +
                                                       "f 3//3 1//1 2//2\nf 1//1 3//3 4//4\n");
    TempDir::write(tmp.scene_dir() / "unpaired.obj",
                   vertices + "vn 0 0 1\nvn 0 1 0\nf 3//1 1//1 2//1\nf 1//2 3//1 4//1\n");
    const auto mesh_of = [&](const std::string& file) {
        const Scene s = parse_scene(with_obj_mesh(file).dump(), tmp.scene_dir() / "scene.json");
        return std::get<TriangleMesh>(s.objects[2].shape);
    };
    const TriangleMesh paired = mesh_of("paired.obj");
    ASSERT_EQ(paired.positions.size(), 4u);
    EXPECT_EQ(paired.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(paired.triangles[1], (std::array<std::uint32_t, 3>{1, 0, 3}));
    expect_vec_near(paired.positions[0], {0, 1, 0});
    expect_vec_near(paired.positions[3], {1, 1, 0});
    expect_vec_near(paired.normals[0], {0, 0, 1});  // normalised: vn 0 0 3
    const TriangleMesh unpaired = mesh_of("unpaired.obj");
    ASSERT_EQ(unpaired.positions.size(), 5u);  // vertex 1 with two normals is two vertices
    EXPECT_EQ(unpaired.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(unpaired.triangles[1], (std::array<std::uint32_t, 3>{3, 0, 4}));
    expect_vec_near(unpaired.positions[3], {0, 0, 0});
    expect_vec_near(unpaired.normals[3], {0, 1, 0});
}

TEST(SceneLoaderTest, ValidSceneWithTransformsAndObjFileLoads) {
    TempDir tmp;
    TempDir::write(tmp.scene_dir() / "meshes_tri.obj", kTriangleObj);
    fs::create_directories(tmp.scene_dir() / "meshes");
    TempDir::write(tmp.scene_dir() / "meshes" / "tri.obj", kTriangleObj);

    json j = with_obj_mesh("meshes/tri.obj");
    // Steps apply in the order written: scale 2, rotate 90° about +z, translate (1, 2, 3).
    j["objects"][2]["transform"] = {{{"scale", 2}},
                                    {{"rotate", {{"axis", {0, 0, 1}}, {"degrees", 90}}}},
                                    {{"translate", {1, 2, 3}}}};
    j["objects"][0]["transform"] = {{{"scale", 0.5}}, {{"translate", {0, 0, -1}}}};
    j["objects"][1]["transform"] = {{{"rotate", {{"axis", {1, 0, 0}}, {"degrees", 90}}}},
                                    {{"translate", {0, 0, -4}}}};
    const fs::path file = tmp.scene_dir() / "scene.json";
    TempDir::write(file, j.dump(2));

    const Scene s = load_scene(file);
    EXPECT_EQ(s.source, file);
    EXPECT_EQ(s.source_sha256.size(), 64u);
    EXPECT_EQ(s.meta.description, "loader test");
    EXPECT_EQ(s.image.width, 8);
    EXPECT_EQ(s.image.height, 6);
    EXPECT_EQ(s.image.supersampling, 1);
    EXPECT_EQ(s.max_trace_level, 2);
    ASSERT_TRUE(s.ambient_light);
    EXPECT_FALSE(s.background);

    const auto* cam = std::get_if<PerspectiveCamera>(&s.camera);
    ASSERT_NE(cam, nullptr);
    EXPECT_EQ(cam->fov_degrees, 50);
    EXPECT_EQ(cam->position, (Vec3{0, 1, 5}));

    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].name, "key");
    EXPECT_TRUE(s.lights[0].shadows);
    EXPECT_TRUE(std::holds_alternative<PointLight>(s.lights[0].kind));
    const auto* spot = std::get_if<SpotLight>(&s.lights[1].kind);
    ASSERT_NE(spot, nullptr);
    EXPECT_TRUE(std::holds_alternative<InverseSquareFalloff>(spot->falloff));
    EXPECT_EQ(std::get<PovraySpotProfile>(spot->profile).radius_degrees, 10);
    EXPECT_EQ(std::get<PovraySpotProfile>(spot->profile).falloff_degrees, 20);

    ASSERT_EQ(s.materials.size(), 2u);
    const Material& red = s.materials[static_cast<std::size_t>(s.objects[0].material)];
    EXPECT_EQ(red.name, "red");
    ASSERT_TRUE(red.ambient && red.diffuse && red.highlight);
    EXPECT_FALSE(red.mirror);
    EXPECT_EQ(red.highlight->model, HighlightModel::kPhong);
    EXPECT_EQ(red.highlight->exponent, 40);
    EXPECT_FALSE(red.highlight->times_n_dot_l);
    const Material& floor = s.materials[static_cast<std::size_t>(s.objects[2].material)];
    EXPECT_EQ(floor.name, "floor");
    EXPECT_FALSE(floor.ambient || floor.highlight || floor.mirror);

    // Sphere: scale 0.5 then translate.
    const auto* ball = std::get_if<Sphere>(&s.objects[0].shape);
    ASSERT_NE(ball, nullptr);
    expect_vec_near(ball->center, {0, 0.5, -1});
    EXPECT_NEAR(ball->radius, 0.5, 1e-12);

    // Plane y = 0 rotated 90° about +x becomes z = 0 with normal +z, then z = −4.
    const auto* ground = std::get_if<Plane>(&s.objects[1].shape);
    ASSERT_NE(ground, nullptr);
    expect_vec_near(ground->normal, {0, 0, 1});
    EXPECT_NEAR(ground->offset, -4, 1e-12);

    // Mesh: v → 2v → rot_z(90°) → + (1, 2, 3); (x, y) ↦ (−y, x) under the rotation.
    const auto* mesh = std::get_if<TriangleMesh>(&s.objects[2].shape);
    ASSERT_NE(mesh, nullptr);
    ASSERT_EQ(mesh->positions.size(), 3u);
    ASSERT_EQ(mesh->triangles.size(), 1u);
    const auto& tri = mesh->triangles[0];
    expect_vec_near(mesh->positions[tri[0]], {1, 2, 3});
    expect_vec_near(mesh->positions[tri[1]], {1, 4, 3});
    expect_vec_near(mesh->positions[tri[2]], {-1, 2, 3});
    ASSERT_EQ(mesh->normals.size(), 3u);
    for (const Vec3& n : mesh->normals) expect_vec_near(n, {0, 1, 0});  // +x rotated to +y

    // The inputs hash covers the mesh file: changing it changes the hash.
    TempDir::write(tmp.scene_dir() / "meshes" / "tri.obj",
                   std::string(kTriangleObj) + "# edited\n");
    EXPECT_NE(load_scene(file).source_sha256, s.source_sha256);
}

// A .glb file gives the mesh an OBJ of the same triangle gives, transformed the same way; its
// bytes join the inputs hash; what the glTF reader refuses is reported at the file's pointer.
TEST(SceneLoaderTest, GlbFileLoadsLikeTheSameObj) {
    TempDir tmp;
    TriangleMesh tri;
    tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tri.triangles = {{0, 1, 2}};
    tri.normals = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    TempDir::write(tmp.scene_dir() / "tri.glb", glb_mesh_bytes(tri));
    TempDir::write(tmp.scene_dir() / "tri.obj", kTriangleObj);
    const json transform = {{{"scale", 2}}, {{"translate", {1, 2, 3}}}};
    const auto mesh_of = [&](const std::string& file) {
        json j = with_obj_mesh(file);
        j["objects"][2]["transform"] = transform;
        const Scene s = parse_scene(j.dump(), tmp.scene_dir() / "scene.json");
        return std::make_pair(std::get<TriangleMesh>(s.objects[2].shape), s.source_sha256);
    };
    const auto [glb, glb_hash] = mesh_of("tri.glb");
    const auto [obj, obj_hash] = mesh_of("tri.obj");
    EXPECT_EQ(glb.positions, obj.positions);
    EXPECT_EQ(glb.triangles, obj.triangles);
    EXPECT_EQ(glb.normals, obj.normals);
    EXPECT_NE(glb_hash, obj_hash);

    tri.positions[2].y = 2;
    TempDir::write(tmp.scene_dir() / "tri.glb", glb_mesh_bytes(tri));
    EXPECT_NE(mesh_of("tri.glb").second, glb_hash);

    TempDir::write(tmp.scene_dir() / "bad.glb", "glTF, but not binary glTF");
    expect_rejected(with_obj_mesh("bad.glb"), "/objects/2/file",
                    "expected a .glb file crosscheck reads", tmp.scene_dir() / "scene.json");
    expect_rejected(with_obj_mesh("missing.glb"), "/objects/2/file",
                    "expected a readable .glb file (cannot read", tmp.scene_dir() / "scene.json");
}

TEST(SceneLoaderTest, MissingSceneFile) {
    try {
        load_scene("/nonexistent/dir/scene.json");
        ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot read the scene file"), std::string::npos);
        EXPECT_EQ(e.file(), "/nonexistent/dir/scene.json");
    }
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

// Enormous meshes are refused before they exhaust memory (the same check at 2^24 by default).
TEST(SceneLoaderTest, MeshOverTheTriangleLimitIsRejected) {
    const std::string text = R"({"crosscheck_scene": 1, "image": {"width": 2, "height": 2},
      "camera": {"type": "orthographic", "position": [0, 0, 1], "look_at": [0, 0, 0],
                 "up": [0, 1, 0], "view_width": 1},
      "lights": [], "materials": {"m": {"diffuse": [1, 1, 1]}},
      "objects": [{"name": "m", "type": "mesh", "material": "m",
                   "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                   "triangles": [[0, 1, 2], [0, 1, 2], [0, 1, 2]]}]})";
    LoadOptions options;
    options.max_triangles = 2;
    try {
        (void)parse_scene(text, "/nonexistent/huge.json", options);
        ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.json_path(), "/objects/0/triangles");
        EXPECT_NE(std::string(e.what()).find("at most 2 triangles"), std::string::npos) << e.what();
    }
    options.max_triangles = 3;
    EXPECT_NO_THROW((void)parse_scene(text, "/nonexistent/huge.json", options));
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

// Version 3: an environment whose map lies beside the scene, in a fresh folder.
class EnvironmentLoading : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("crosscheck-loader-env-" + std::to_string(::getpid()) + "-" +
                testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
        Image sky(8, 4);
        for (float& v : sky.pixels) v = 0.5f;
        write_image(sky, dir_ / "sky.exr");
    }
    void TearDown() override { fs::remove_all(dir_); }

    json scene(const json& environment) const {
        json j = base_scene();
        j["crosscheck_scene"] = 3;
        j["environment"] = environment;
        // No highlight under an environment: no reference renderer makes the pair.
        for (auto& [name, m] : j["materials"].items()) m.erase("highlight");
        return j;
    }
    static json environment(const std::string& file = "sky.exr") {
        return {{"file", file},
                {"strength", 1},
                {"rotation_degrees", 0},
                {"interpolation", "closest"},
                {"visible_to_camera", true},
                {"sampling", "importance"},
                {"samples", 4},
                {"seed", 1}};
    }
    void expect_map_rejected(const Image& map, const std::string& name,
                             const std::string& expected) const {
        write_image(map, dir_ / name);
        expect_rejected(scene(environment(name)), "/environment/file", expected,
                        dir_ / "scene.json");
    }
    fs::path dir_;
};

TEST_F(EnvironmentLoading, AValidMapLoadsWithItsTexels) {
    const Scene s = parse_scene(scene(environment()).dump(), dir_ / "scene.json");
    ASSERT_TRUE(s.environment);
    EXPECT_EQ(s.environment->map.width, 8);
    EXPECT_EQ(s.environment->map.at(3, 2).g, 0.5f);
    // The texels are part of the inputs hash.
    Image brighter(8, 4);
    for (float& v : brighter.pixels) v = 0.6f;
    write_image(brighter, dir_ / "sky.exr");
    EXPECT_NE(parse_scene(scene(environment()).dump(), dir_ / "scene.json").source_sha256,
              s.source_sha256);
}

// "environment" is the environment's name as a light (scene.h Environment::kLightName): no light
// of a scene with an environment takes it; a scene without one may.
TEST_F(EnvironmentLoading, NoLightTakesTheEnvironmentsName) {
    json j = scene(environment());
    j["lights"][1]["name"] = "environment";
    expect_rejected(j, "/lights/1/name", "expected a name other than \"environment\"",
                    dir_ / "scene.json");
    json without = base_scene();
    without["lights"][1]["name"] = "environment";
    EXPECT_EQ(parse_scene(without.dump(), kFile).lights[1].name, "environment");
}

TEST_F(EnvironmentLoading, BadMapsAreRejectedNamingTheFile) {
    expect_rejected(scene(environment("none.exr")), "/environment/file", "a readable float EXR",
                    dir_ / "scene.json");
    expect_map_rejected(Image(4, 4), "square.exr", "width = 2 x height");
    Image negative(8, 4);
    negative.pixels[3 * (2 * 8 + 5) + 1] = -0.25f;
    expect_map_rejected(negative, "negative.exr", "-0.250000 at texel (5, 2) channel 1");
    Image nan(8, 4);
    nan.pixels[0] = std::numeric_limits<float>::quiet_NaN();
    expect_map_rejected(nan, "nan.exr", "a map of finite radiances in [0, 1e15]");
    write_image(Image(8, 4), dir_ / "sky.png");
    expect_rejected(scene(environment("sky.png")), "/environment/file", "a float EXR file",
                    dir_ / "scene.json");
    expect_rejected(scene(environment("../outside.exr")), "/environment/file",
                    "a path inside the scene's folder", dir_ / "scene.json");
}

TEST_F(EnvironmentLoading, EveryKeyIsStatedAndChecked) {
    json j = scene(environment());
    j["environment"].erase("sampling");
    expect_rejected(j, "/environment/sampling", "missing required key", dir_ / "scene.json");
    j = scene(environment());
    j["environment"]["interpolation"] = "linear";
    expect_rejected(j, "/environment/interpolation", "\"closest\"", dir_ / "scene.json");
    j = scene(environment());
    j["crosscheck_scene"] = 2;
    expect_rejected(j, "/environment", "a key of scene format version 3", dir_ / "scene.json");
    j = scene(environment());
    j["background"] = {0.1, 0.1, 0.1};
    expect_rejected(j, "/background", "no background where the environment is visible",
                    dir_ / "scene.json");
    j = scene(environment());
    j["materials"]["red"]["transmission"] = {
        {"color", {1, 1, 1}}, {"filter", 0}, {"transmit", 0.5}, {"conserve_energy", false}};
    j["max_trace_level"] = 2;
    for (json& o : j["objects"]) o["interior"] = {{"ior", 1.5}};
    expect_rejected(j, "/materials/red/transmission", "no reference renderer makes the pair",
                    dir_ / "scene.json");
    j = scene(environment());
    j["materials"]["red"]["mirror"] = {0.5, 0.5, 0.5};
    j["max_trace_level"] = 2;
    EXPECT_NO_THROW(parse_scene(j.dump(), dir_ / "scene.json"));
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

json gi_base() {
    json j = base_scene();
    j["crosscheck_scene"] = 3;
    j["global_illumination"] = {{"bounces", 2}, {"samples", 4}, {"seed", 1}};
    j.erase("ambient_light");
    for (auto& [name, m] : j["materials"].items()) {
        m.erase("ambient");
        m.erase("highlight");
    }
    return j;
}

TEST(SceneLoaderTest, GlobalIlluminationTakesBrdfsOnly) {
    EXPECT_TRUE(parse_scene(gi_base().dump(), kFile).global_illumination);
    json j = gi_base();
    j["global_illumination"].erase("bounces");
    expect_rejected(j, "/global_illumination/bounces", "missing required key");
    j = gi_base();
    j["materials"]["red"]["highlight"] = {{"model", "phong"},
                                          {"weight", {0.5, 0.5, 0.5}},
                                          {"exponent", 10},
                                          {"times_n_dot_l", false}};
    expect_rejected(j, "/materials/red/highlight", "a term that is not a BRDF");
    j = gi_base();
    j["ambient_light"] = {0.1, 0.1, 0.1};
    expect_rejected(j, "/ambient_light", "no ambient_light with global_illumination");
    j = gi_base();
    j["crosscheck_scene"] = 2;
    expect_rejected(j, "/global_illumination", "a key of scene format version 3");
}

TEST(SceneLoaderTest, EmissionNeedsGlobalIllumination) {
    json j = gi_base();
    j["materials"]["red"]["emission"] = {1, 1, 1};
    const Scene s = parse_scene(j.dump(), kFile);
    EXPECT_TRUE(std::any_of(s.materials.begin(), s.materials.end(),
                            [](const Material& m) { return m.name == "red" && m.emission; }));
    j.erase("global_illumination");
    expect_rejected(j, "/materials/red/emission",
                    "emission in a scene without global_illumination");
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

// Measured materials (version 4): a scene in <tmp>/scenes with its table in tables/.
class MeasuredLoading : public ::testing::Test {
  protected:
    void SetUp() override {
        fs::create_directories(tmp_.scene_dir() / "tables");
        MerlTable t;
        t.stored[3 * merl_cell(1, 2, 3) + 2] = 0.5;
        t.stored[7] = -1;  // unmeasured: kept
        write_merl_table(t, tmp_.scene_dir() / "tables" / "t.binary");
    }
    json scene(const std::string& file = "tables/t.binary") const {
        json j = base_scene();
        j["crosscheck_scene"] = 4;
        j["materials"]["red"]["measured"] = {
            {"file", file}, {"lookup", "nearest"}, {"weight", {0.5, 1, 2}}};
        return j;
    }
    fs::path file() const { return tmp_.scene_dir() / "scene.json"; }
    TempDir tmp_;
};

TEST_F(MeasuredLoading, LoadsTheTableItsLookupAndWeight) {
    const Scene s = parse_scene(scene().dump(), file());
    const Material& red = s.materials[0].name == "red" ? s.materials[0] : s.materials[1];
    ASSERT_TRUE(red.measured);
    EXPECT_EQ(red.measured->file, "tables/t.binary");
    EXPECT_EQ(red.measured->lookup, MeasuredLookup::kNearest);
    EXPECT_EQ(red.measured->weight, (Rgb{0.5, 1, 2}));
    EXPECT_EQ(red.measured->table->value(merl_cell(1, 2, 3), 2), 0.5);
    EXPECT_EQ(count_unmeasured(*red.measured->table), 1u);
    // The table's bytes are an input: another table, another hash.
    MerlTable other;
    write_merl_table(other, tmp_.scene_dir() / "tables" / "t.binary");
    EXPECT_NE(parse_scene(scene().dump(), file()).source_sha256, s.source_sha256);
}

// A table the caller holds (LoadOptions::merl_tables, as a measured twin's are) is taken by the
// name the scene gives it, shared, and no file is read: none exists under that name.
TEST_F(MeasuredLoading, TakesATableHandedOverInMemory) {
    auto held = std::make_shared<const MerlTable>();
    LoadOptions o;
    o.merl_tables["tables/in-memory.binary"] = held;
    const Scene s = parse_scene(scene("tables/in-memory.binary").dump(), file(), o);
    const Material& red = s.materials[0].name == "red" ? s.materials[0] : s.materials[1];
    ASSERT_TRUE(red.measured);
    EXPECT_EQ(red.measured->table, held);
    EXPECT_EQ(red.measured->file, "tables/in-memory.binary");
    // A name it does not hold is read from the file, as without the option.
    const Scene t = parse_scene(scene().dump(), file(), o);
    const Material& red_t = t.materials[0].name == "red" ? t.materials[0] : t.materials[1];
    EXPECT_EQ(red_t.measured->table->value(merl_cell(1, 2, 3), 2), 0.5);
}

// meta.measured_twin (version 4): a compared scene whose glossy lobes, all isotropic, its twin
// measures.
TEST(MeasuredTwinMeta, NeedsVersion4ATolerancedSceneAndIsotropicGlossyLobes) {
    json j = base_scene();
    j["crosscheck_scene"] = 4;
    j["meta"]["tolerance"] = {
        {"fail_steps", 2}, {"fail_percent", 0.1}, {"hard_fail", 0.001}, {"reason", "test"}};
    j["meta"]["references"] = {"blender"};
    j["meta"]["measured_twin"] = {{"lookup", "trilinear"}};
    j["materials"]["red"]["glossy"] = {{"model", "ggx"}, {"weight", {1, 1, 1}}, {"roughness", 0.3}};
    const Scene s = parse_scene(j.dump(), kFile);
    ASSERT_TRUE(s.meta.measured_twin);
    EXPECT_EQ(*s.meta.measured_twin, MeasuredLookup::kTrilinear);
    // Written back as read.
    EXPECT_EQ(scene_json(s)["meta"]["measured_twin"], j["meta"]["measured_twin"]);

    json k = j;
    k["crosscheck_scene"] = 3;
    expect_rejected(k, "/meta/measured_twin", "a key of scene format version 4");
    k = j;
    k["meta"]["measured_twin"]["lookup"] = "cubic";
    expect_rejected(k, "/meta/measured_twin/lookup", "\"nearest\" or \"trilinear\"");
    k = j;
    k["meta"].erase("tolerance");
    k["meta"].erase("references");
    expect_rejected(k, "/meta/tolerance", "missing required key");
    k = j;
    k["materials"]["red"].erase("glossy");
    expect_rejected(k, "/meta/measured_twin", "a glossy lobe in the scene");
    k = j;
    k["materials"]["red"]["glossy"] = {{"model", "ggx"},
                                       {"weight", {1, 1, 1}},
                                       {"alpha_x", 0.1},
                                       {"alpha_y", 0.2},
                                       {"tangent", {1, 0, 0}}};
    expect_rejected(k, "/materials/red/glossy", "an isotropic lobe (alpha_x = alpha_y)");
}

TEST_F(MeasuredLoading, EveryKeyIsStatedAndChecked) {
    json j = scene();
    j["crosscheck_scene"] = 3;
    expect_rejected(j, "/materials/red/measured", "a key of scene format version 4", file());
    j = scene();
    j["materials"]["red"]["measured"]["lookup"] = "cubic";
    expect_rejected(j, "/materials/red/measured/lookup", "\"nearest\" or \"trilinear\"", file());
    j = scene();
    j["materials"]["red"]["measured"].erase("weight");
    expect_rejected(j, "/materials/red/measured/weight", "missing required key", file());
    j = scene();
    j["materials"]["red"]["measured"]["scale"] = 1;
    expect_rejected(j, "/materials/red/measured/scale", "unknown key", file());
    expect_rejected(scene("../outside.binary"), "/materials/red/measured/file",
                    "a path inside the scene's folder", file());
    expect_rejected(scene("tables/none.binary"), "/materials/red/measured/file",
                    "a readable MERL table", file());
    TempDir::write(tmp_.scene_dir() / "tables" / "short.binary", std::string(100, '\0'));
    expect_rejected(scene("tables/short.binary"), "/materials/red/measured/file",
                    "this file has 100", file());
}

}  // namespace
}  // namespace cc
