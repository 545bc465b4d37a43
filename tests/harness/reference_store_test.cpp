// References on disk: layout, bit-exact round trip with embedded provenance, missing and
// corrupted references, and no temporary files left behind.
#include "harness/store/reference_store.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "temp_dir.h"

namespace cc {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

Image test_image() {
    Image image(5, 3);
    // Values an 8- or 16-bit or half-float store would change: the EXR must keep float32 bits.
    const float specials[] = {0.1f,      1.0f / 3,  2.8f,    65536.5f, 1e-7f, -0.25f,
                              1.17e-38f, 123456.7f, 0.7071f, 0.0f,     1e30f};
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        image.pixels[i] = specials[i % std::size(specials)] * static_cast<float>(1 + i % 7);
    }
    return image;
}

json test_provenance() {
    return {{"renderer", "povray"},
            {"renderer_version", "3.7.0.10"},
            {"scene", "tiny.json"},
            {"scene_sha256", std::string(64, 'a')},
            {"commands", {"povray +Iscene.pov '+Oout file.png'", "second \"quoted\" line\n"}},
            {"light_scale_k", 4.0},
            {"encoding_step", 4.0 / 65535},
            {"approximations", json::array({{{"what", "light 'a'"}, {"relative_bound", 1e-8}}})},
            {"unicode", "café ∑"}};
}

std::vector<std::uint32_t> bits(const Image& image) {
    std::vector<std::uint32_t> out(image.pixels.size());
    std::memcpy(out.data(), image.pixels.data(), out.size() * sizeof(float));
    return out;
}

TEST(ReferenceStoreTest, PathsFollowTheLayout) {
    const ReferencePaths p = reference_paths("/refs", "povray", "two_spheres");
    EXPECT_EQ(p.image, fs::path("/refs/povray/two_spheres.exr"));
    EXPECT_EQ(p.sidecar, fs::path("/refs/povray/two_spheres.json"));
    const ReferencePaths q = reference_paths("references", "blender", "a.b");
    EXPECT_EQ(q.image, fs::path("references/blender/a.b.exr"));
    EXPECT_EQ(q.sidecar, fs::path("references/blender/a.b.json"));
}

TEST(ReferenceStoreTest, WriteThenReadRoundTripsBitExactly) {
    const test::TempDir dir;
    const ReferencePaths paths = reference_paths(dir.path() / "references", "povray", "tiny");
    const Reference written{test_image(), test_provenance()};
    write_reference(paths, written);  // creates references/povray/

    const std::optional<Reference> read = read_reference(paths);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(read->image.width, written.image.width);
    EXPECT_EQ(read->image.height, written.image.height);
    EXPECT_EQ(bits(read->image), bits(written.image));
    EXPECT_EQ(read->provenance, written.provenance);

    const std::optional<json> provenance = read_provenance(paths);
    ASSERT_TRUE(provenance.has_value());
    EXPECT_EQ(*provenance, written.provenance);

    // The sidecar is the same provenance, readable on its own.
    std::ifstream sidecar(paths.sidecar);
    EXPECT_EQ(json::parse(sidecar), written.provenance);
}

TEST(ReferenceStoreTest, WriteLeavesOnlyTheImageAndTheSidecar) {
    const test::TempDir dir;
    const ReferencePaths paths = reference_paths(dir.path(), "povray", "tiny");
    write_reference(paths, {test_image(), test_provenance()});
    const std::vector<std::string> want = {"povray", "povray/tiny.exr", "povray/tiny.json"};
    EXPECT_EQ(test::list_tree(dir.path()), want);

    // Overwriting replaces both, still without leftovers.
    json changed = test_provenance();
    changed["light_scale_k"] = 8.0;
    Image other(2, 2);
    other.pixels.assign(other.pixels.size(), 0.5f);
    write_reference(paths, {other, changed});
    EXPECT_EQ(test::list_tree(dir.path()), want);
    const auto read = read_reference(paths);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(read->image.width, 2);
    EXPECT_EQ(read->provenance, changed);
}

TEST(ReferenceStoreTest, MissingReferenceIsNullopt) {
    const test::TempDir dir;
    const ReferencePaths paths = reference_paths(dir.path(), "povray", "absent");
    EXPECT_FALSE(read_provenance(paths).has_value());
    EXPECT_FALSE(read_reference(paths).has_value());
    EXPECT_TRUE(test::list_tree(dir.path()).empty());
}

// The message of the std::runtime_error `f` throws ("" and a test failure if none).
template <typename F>
std::string runtime_error_of(F f) {
    try {
        f();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no std::runtime_error thrown";
    return {};
}

TEST(ReferenceStoreTest, GarbageExrThrowsNamingTheFile) {
    const test::TempDir dir;
    const ReferencePaths paths = reference_paths(dir.path(), "povray", "garbage");
    fs::create_directories(paths.image.parent_path());
    {
        std::ofstream out(paths.image, std::ios::binary);
        out << "this is not an OpenEXR file\x01\x02\x03 at all";
    }
    const std::string m1 = runtime_error_of([&] { read_reference(paths); });
    EXPECT_NE(m1.find(paths.image.string()), std::string::npos) << m1;
    const std::string m2 = runtime_error_of([&] { read_provenance(paths); });
    EXPECT_NE(m2.find(paths.image.string()), std::string::npos) << m2;
}

TEST(ReferenceStoreTest, TruncatedExrThrowsNamingTheFile) {
    const test::TempDir dir;
    const ReferencePaths paths = reference_paths(dir.path(), "povray", "truncated");
    // Large enough that the pixel data spans several chunks past the header.
    Image image(64, 64);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        image.pixels[i] = static_cast<float>(i % 977) * 0.001f;
    }
    write_reference(paths, {image, test_provenance()});
    const auto size = fs::file_size(paths.image);
    for (const double keep : {0.5, 0.05}) {
        SCOPED_TRACE("kept " + std::to_string(keep));
        fs::resize_file(paths.image, static_cast<std::uintmax_t>(static_cast<double>(size) * keep));
        const std::string m = runtime_error_of([&] { read_reference(paths); });
        EXPECT_NE(m.find(paths.image.string()), std::string::npos) << m;
    }
}

TEST(ReferenceStoreTest, ImageWithoutProvenanceThrowsNamingTheFile) {
    // A valid EXR that is not a reference: no crosscheck:provenance attribute.
    const test::TempDir dir;
    const ReferencePaths paths = reference_paths(dir.path(), "povray", "bare");
    fs::create_directories(paths.image.parent_path());
    write_image(test_image(), paths.image);
    const std::string m = runtime_error_of([&] { read_provenance(paths); });
    EXPECT_NE(m.find(paths.image.string()), std::string::npos) << m;
    EXPECT_NE(m.find("provenance"), std::string::npos) << m;

    // An empty file is unreadable.
    { std::ofstream out(paths.image, std::ios::binary | std::ios::trunc); }
    const std::string m2 = runtime_error_of([&] { read_reference(paths); });
    EXPECT_NE(m2.find(paths.image.string()), std::string::npos) << m2;
}

}  // namespace
}  // namespace cc
