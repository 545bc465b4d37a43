// POV-Ray runs sandboxed: it can write only inside its fresh work folder (every other mount is
// read-only in its private mount namespace) and shell-outs are forbidden (povray.conf), so even
// a hostile .pov file could not write elsewhere. The exporter never writes directives; this
// tests the second line of defence.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "harness/process/subprocess.h"
#include "harness/references/povray_renderer.h"

namespace cc {
namespace {

// POV-Ray's own povray.conf restriction lets both of these through (see povray_renderer.cpp).
TEST(PovraySandbox, WritesOutsideTheWorkFolderAreRefused) {
    if (!find_executable("povray")) GTEST_SKIP() << "povray not installed";
    const auto target = std::filesystem::temp_directory_path() /
                        ("crosscheck-escape-" + std::to_string(::getpid()) + ".txt");
    std::filesystem::remove(target);
    const std::string pov = "#version 3.7;\n#fopen Out \"" + target.string() +
                            "\" write\n#write(Out, \"escaped\")\n#fclose Out\n"
                            "background { rgb 0 }\n";
    EXPECT_THROW((void)render_pov_text(pov, 4, 4, {}), RendererFailure);
    EXPECT_FALSE(std::filesystem::exists(target)) << "POV-Ray wrote outside its work folder";
    std::filesystem::remove(target);
}

TEST(PovraySandbox, WritesBesideTheWorkFolderAreRefused) {
    if (!find_executable("povray")) GTEST_SKIP() << "povray not installed";
    // "../" from the work folder: its parent, the system's temporary directory.
    const std::string name = "crosscheck-beside-" + std::to_string(::getpid()) + ".txt";
    const auto target = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove(target);
    const std::string pov =
        "#version 3.7;\n#fopen Out \"../" + name + "\" write\n#fclose Out\nbackground { rgb 0 }\n";
    EXPECT_THROW((void)render_pov_text(pov, 4, 4, {}), RendererFailure);
    EXPECT_FALSE(std::filesystem::exists(target)) << "POV-Ray wrote beside its work folder";
    std::filesystem::remove(target);
}

TEST(PovraySandbox, ShellOutsAreRefused) {
    if (!find_executable("povray")) GTEST_SKIP() << "povray not installed";
    const auto target = std::filesystem::temp_directory_path() /
                        ("crosscheck-shell-" + std::to_string(::getpid()) + ".txt");
    const std::string pov =
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
        "#system \"touch " +
        target.string() + "\"\nbackground { rgb 0 }\n";
    try {
        (void)render_pov_text(pov, 4, 4, {});
    } catch (const RendererFailure&) {
    }
    EXPECT_FALSE(std::filesystem::exists(target)) << "POV-Ray ran a shell command";
    std::filesystem::remove(target);
}

TEST(PovraySandbox, WritesInsideTheWorkFolderAreAllowed) {
    if (!find_executable("povray")) GTEST_SKIP() << "povray not installed";
    const std::string pov =
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
        "#fopen Out \"inside.txt\" write\n#fclose Out\nbackground { rgb 0.25 }\n";
    const Image image = render_pov_text(pov, 4, 4, {});
    EXPECT_NEAR(image.at(0, 0).r, 0.25, 1e-4);
}

}  // namespace
}  // namespace cc
