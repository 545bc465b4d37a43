// Scene strings never become Python code: the Blender exporter writes data, and the one fixed
// script that reads it evaluates none of it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/sha256.h"
#include "exporters/blender/blender_exporter.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

TEST(BlenderSecurity, TheScriptEvaluatesNothing) {
    const std::string script = read_file_bytes(CROSSCHECK_BLENDER_SCRIPT);
    for (const char* forbidden :
         {"eval(", "exec(", "compile(", "__import__", "os.system", "subprocess", "pickle"}) {
        EXPECT_EQ(script.find(forbidden), std::string::npos) << forbidden;
    }
}

TEST(BlenderSecurity, HostileNamesStayData) {
    const std::string hostile = "x\"); import os; os.system('touch /tmp/pwned') #\n'''";
    nlohmann::json j = nlohmann::json::parse(read_file_bytes(
        std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / "blender-lambert-point.json"));
    j["lights"][0]["name"] = hostile;
    j["objects"][0]["name"] = hostile + "2";
    const Scene scene = parse_scene(j.dump(), "/nonexistent/hostile.json");
    const nlohmann::json data = export_blender(scene);
    // The export is JSON: its text parses back to the same value, names and all.
    EXPECT_EQ(nlohmann::json::parse(data.dump()), data);
}

TEST(BlenderSecurity, TheEnvironmentMapIsAPlainFileOfTheJobFolder) {
    // The data names the map by the plain name the renderer writes it under in Blender's job
    // folder, never by the scene's path; the script opens no other name.
    const auto file =
        std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / "env-lambert-forest.json";
    const Scene scene = load_scene(file);
    const nlohmann::json data = export_blender(scene);
    EXPECT_EQ(data["environment"]["file"], "environment.exr");
    EXPECT_EQ(data.dump().find("forest"), std::string::npos);
    const std::string script = read_file_bytes(CROSSCHECK_BLENDER_SCRIPT);
    EXPECT_NE(script.find("plain_file_name(env[\"file\"])"), std::string::npos);
}

}  // namespace
}  // namespace cc
