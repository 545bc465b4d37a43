// engine/image_io (OpenEXR and libpng) against OpenImageIO, which wrote and read crosscheck's
// images before: the same pixels bit for bit in both directions, the same EXR channels,
// compression and attributes. The only test executable besides the comparison's library that
// links OpenImageIO.
#include "image/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "core/regular_file.h"
#include "tests/harness/temp_dir.h"

namespace cc {
namespace {

namespace fs = std::filesystem;

OIIO::ImageBuf wrap(const Image& image) {
    return OIIO::ImageBuf(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT),
                          const_cast<float*>(image.pixels.data()));
}

// `values` laid out row by row at an odd width, so that rows end mid-vector.
Image image_of(const std::vector<float>& values, int width = 331) {
    const std::size_t pixels = (values.size() + 2) / 3;
    const int height = static_cast<int>((pixels + width - 1) / width);
    Image image(width, height);
    std::copy(values.begin(), values.end(), image.pixels.begin());
    return image;
}

// Every float from -0.01 to 1.01 in steps of 2^-20, and every 8-bit threshold's neighbours.
std::vector<float> encoding_sweep() {
    std::vector<float> v;
    for (double x = -0.01; x <= 1.01; x += 1.0 / (1 << 20)) v.push_back(static_cast<float>(x));
    for (float f : {0.f, 1.f, -0.f, 1e-38f, 0.0031308f, 2.f, 1e30f}) v.push_back(f);
    v.push_back(std::numeric_limits<float>::quiet_NaN());
    v.push_back(std::numeric_limits<float>::infinity());
    v.push_back(-std::numeric_limits<float>::infinity());
    return v;
}

std::vector<unsigned char> oiio_read_uint8(const fs::path& file) {
    OIIO::ImageBuf buf(file.string());
    EXPECT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) << buf.geterror();
    std::vector<unsigned char> out(buf.spec().image_pixels() * buf.spec().nchannels);
    buf.get_pixels(buf.roi(), OIIO::TypeDesc::UINT8, out.data());
    return out;
}

bool same_bits(const float* a, const float* b, std::size_t n) {
    return std::memcmp(a, b, n * sizeof(float)) == 0;
}

TEST(ImageIoTest, SrgbPngHasOpenImageIOsBytesForEveryValue) {
    const test::TempDir dir;
    const Image image = image_of(encoding_sweep());
    write_image(image, dir.path() / "ours.png");
    // What image_io wrote through OpenImageIO: colorconvert to sRGB, written as UINT8.
    const OIIO::ImageBuf srgb = OIIO::ImageBufAlgo::colorconvert(wrap(image), "linear", "sRGB");
    ASSERT_TRUE(srgb.write((dir.path() / "oiio.png").string(), OIIO::TypeDesc::UINT8));
    EXPECT_EQ(oiio_read_uint8(dir.path() / "ours.png"), oiio_read_uint8(dir.path() / "oiio.png"));
}

TEST(ImageIoTest, AsStoredPngHasOpenImageIOsBytesForEveryValue) {
    const test::TempDir dir;
    const Image image = image_of(encoding_sweep());
    write_image(image, dir.path() / "ours.png", {}, {.png = PngValues::kAsStored});
    ASSERT_TRUE(wrap(image).write((dir.path() / "oiio.png").string(), OIIO::TypeDesc::UINT8));
    EXPECT_EQ(oiio_read_uint8(dir.path() / "ours.png"), oiio_read_uint8(dir.path() / "oiio.png"));
}

TEST(ImageIoTest, PngsReadAsOpenImageIOReadsThemAtEveryValue) {
    const test::TempDir dir;
    for (const auto type : {OIIO::TypeDesc::UINT16, OIIO::TypeDesc::UINT8}) {
        const int levels = type == OIIO::TypeDesc::UINT16 ? 65536 : 256;
        std::vector<float> values;
        for (int i = 0; i < levels; ++i) {
            values.push_back(static_cast<float>(i) / static_cast<float>(levels - 1));
        }
        const Image image = image_of(values, 97);
        const fs::path file = dir.path() / "levels.png";
        ASSERT_TRUE(wrap(image).write(file.string(), type));
        OIIO::ImageBuf expected(file.string());
        ASSERT_TRUE(expected.read(0, 0, true, OIIO::TypeDesc::FLOAT));
        Image oiio(image.width, image.height);
        expected.get_pixels(expected.roi(), OIIO::TypeDesc::FLOAT, oiio.pixels.data());
        const Image ours = read_image(file);
        ASSERT_EQ(ours.pixels.size(), oiio.pixels.size());
        EXPECT_TRUE(same_bits(ours.pixels.data(), oiio.pixels.data(), oiio.pixels.size()))
            << levels << " levels";
    }
}

TEST(ImageIoTest, ExrKeepsEveryBitChannelsCompressionAndAttributes) {
    const test::TempDir dir;
    std::vector<float> values = encoding_sweep();
    for (std::uint32_t bits = 1; bits < 4096; ++bits) values.push_back(std::bit_cast<float>(bits));
    const Image image = image_of(values);
    const fs::path file = dir.path() / "ours.exr";
    write_image(image, file, {{"crosscheck:provenance", "{\"a\": 1}\n"}});

    OIIO::ImageBuf buf(file.string());
    ASSERT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << buf.geterror();
    const OIIO::ImageSpec& spec = buf.spec();
    EXPECT_EQ(spec.nchannels, 3);
    EXPECT_EQ(spec.channelnames, (std::vector<std::string>{"R", "G", "B"}));
    EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
    EXPECT_EQ(spec.get_string_attribute("crosscheck:provenance"), "{\"a\": 1}\n");
    EXPECT_FALSE(spec.get_string_attribute("DateTime").empty());
    Image oiio(image.width, image.height);
    buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, oiio.pixels.data());
    EXPECT_TRUE(same_bits(oiio.pixels.data(), image.pixels.data(), image.pixels.size()));

    const Image back = read_image(file);
    EXPECT_TRUE(same_bits(back.pixels.data(), image.pixels.data(), image.pixels.size()));
    EXPECT_EQ(read_exr_metadata(file).at("crosscheck:provenance"), "{\"a\": 1}\n");

    const fs::path plain = dir.path() / "plain.exr";
    write_image(image, plain, {}, {.exr = ExrCompression::kNone});
    OIIO::ImageBuf uncompressed(plain.string());
    ASSERT_TRUE(uncompressed.read(0, 0, true, OIIO::TypeDesc::FLOAT));
    EXPECT_EQ(uncompressed.spec().get_string_attribute("compression"), "none");
    const Image plain_back = read_image(plain);
    EXPECT_TRUE(same_bits(plain_back.pixels.data(), image.pixels.data(), image.pixels.size()));
}

TEST(ImageIoTest, ReadsExrsOpenImageIOWroteInFloatAndHalf) {
    const test::TempDir dir;
    const Image image = image_of(encoding_sweep());
    for (const auto type : {OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::HALF}) {
        OIIO::ImageBuf buf = wrap(image);
        buf.specmod().attribute("crosscheck:provenance", "p");
        const fs::path file = dir.path() / "oiio.exr";
        ASSERT_TRUE(buf.write(file.string(), type));
        OIIO::ImageBuf expected(file.string());
        ASSERT_TRUE(expected.read(0, 0, true, OIIO::TypeDesc::FLOAT));
        Image oiio(image.width, image.height);
        expected.get_pixels(expected.roi(), OIIO::TypeDesc::FLOAT, oiio.pixels.data());
        const Image ours = read_image(file);
        EXPECT_TRUE(same_bits(ours.pixels.data(), oiio.pixels.data(), oiio.pixels.size()));
        EXPECT_EQ(read_exr_metadata(file).at("crosscheck:provenance"), "p");
    }
}

TEST(ImageIoTest, RefusesWhatItCannotWriteOrReadExactly) {
    const test::TempDir dir;
    const Image image(4, 4);
    EXPECT_THROW(write_image(image, dir.path() / "x.tif"), std::invalid_argument);
    EXPECT_FALSE(fs::exists(dir.path() / "x.tif"));
    EXPECT_TRUE(writable_image_extension("a/B.EXR"));
    EXPECT_FALSE(writable_image_extension("a/b.jpg"));
    // A grey PNG and an RGBA PNG have no three channels to read as stored.
    for (const int channels : {1, 4}) {
        const fs::path file = dir.path() / "other.png";
        OIIO::ImageBuf buf(OIIO::ImageSpec(4, 4, channels, OIIO::TypeDesc::UINT8));
        ASSERT_TRUE(buf.write(file.string()));
        try {
            read_image(file);
            ADD_FAILURE() << channels << " channels read";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        }
    }
}

// A 12000x6000 black half EXR, ZIP-compressed, written one scanline at a time: under 1 MB on
// disk, 864 MB as float RGB.
// An EXR of 12000x6000 zeros, 864 MB as float RGB, in 28 KB (tests/CMakeLists.txt says how it
// is made).
fs::path exr_bomb() {
    return fs::path(CROSSCHECK_SOURCE_DIR) / "tests" / "images" / "data" / "bomb-12000x6000.exr";
}

long peak_rss_kb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

std::string error_of(const fs::path& file, const ImageLimits& limits = {}) {
    try {
        read_image(file, limits);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "no error";
}

TEST(ImageIoTest, AnExrOverTheLimitIsRefusedFromItsHeaderBeforeAnyPixelIsAllocated) {
    const fs::path bomb = exr_bomb();
    EXPECT_LT(fs::file_size(bomb), 2'000'000u);
    const long before = peak_rss_kb();
    EXPECT_EQ(error_of(bomb), bomb.string() +
                                  ": the image is 12000x6000, over the limit of 16384 per side "
                                  "and 33554432 pixels (not decoded)");
    // Decoding it would take 864 MB; the refusal reads a header.
    EXPECT_LT(peak_rss_kb() - before, 20'000);
    // A size asked for is checked first, and told apart.
    try {
        read_image(bomb, ImageLimits::exactly(160, 120));
        ADD_FAILURE() << "read";
    } catch (const ImageSizeMismatch& e) {
        EXPECT_EQ(e.width, 12000);
        EXPECT_EQ(e.height, 6000);
        EXPECT_EQ(std::string(e.what()),
                  bomb.string() + ": the image is 12000x6000, expected 160x120 (not decoded)");
    }
    EXPECT_LT(peak_rss_kb() - before, 20'000);
}

TEST(ImageIoTest, SizesWithinTheLimitsAreReadAndOthersRefused) {
    const test::TempDir dir;
    const Image image(8, 4);
    for (const char* name : {"small.exr", "small.png"}) {
        const fs::path file = dir.path() / name;
        write_image(image, file);
        EXPECT_EQ(read_image(file).width, 8);
        EXPECT_EQ(read_image(file, ImageLimits::exactly(8, 4)).height, 4);
        EXPECT_THROW(read_image(file, ImageLimits::exactly(4, 8)), ImageSizeMismatch);
        EXPECT_NE(error_of(file, {.max_side = 7}).find("8x4, over the limit of 7 per side"),
                  std::string::npos)
            << name;
        EXPECT_NE(error_of(file, {.max_pixels = 31}).find("and 31 pixels"), std::string::npos);
    }
    // A PNG wider than 16384 is refused from its IHDR.
    const fs::path wide = dir.path() / "wide.png";
    ASSERT_TRUE(
        OIIO::ImageBuf(OIIO::ImageSpec(16385, 1, 3, OIIO::TypeDesc::UINT8)).write(wide.string()));
    EXPECT_EQ(error_of(wide), wide.string() +
                                  ": the image is 16385x1, over the limit of 16384 per side and "
                                  "33554432 pixels (not decoded)");
}

TEST(ImageIoTest, ADataWindowOtherThanTheDisplayWindowFromTheOriginIsRefused) {
    const test::TempDir dir;
    const fs::path file = dir.path() / "window.exr";
    OIIO::ImageSpec spec(16, 8, 3, OIIO::TypeDesc::FLOAT);
    spec.x = spec.y = 100;
    spec.full_x = spec.full_y = 0;
    spec.full_width = spec.full_height = 200;
    ASSERT_TRUE(OIIO::ImageBuf(spec).write(file.string()));
    EXPECT_EQ(error_of(file), file.string() +
                                  ": the data window is 16x8 from (100, 100), the display window "
                                  "200x200 from (0, 0); expected both the same, from (0, 0)");
    // The same frames, both away from the origin.
    spec.full_x = spec.full_y = 100;
    spec.full_width = 16;
    spec.full_height = 8;
    ASSERT_TRUE(OIIO::ImageBuf(spec).write(file.string()));
    EXPECT_NE(error_of(file).find("the data window is 16x8 from (100, 100), the display window "
                                  "16x8 from (100, 100)"),
              std::string::npos);
}

TEST(ImageIoTest, OnlyRgbAndAlphaChannelsAreRead) {
    const test::TempDir dir;
    const fs::path file = dir.path() / "channels.exr";
    const auto write = [&](std::vector<std::string> names) {
        OIIO::ImageSpec spec(4, 4, static_cast<int>(names.size()), OIIO::TypeDesc::FLOAT);
        spec.channelnames = std::move(names);
        spec.alpha_channel = -1;
        OIIO::ImageBuf buf(spec);
        const float grey[4] = {0.25f, 0.25f, 0.25f, 1.f};
        OIIO::ImageBufAlgo::fill(buf, grey);
        EXPECT_TRUE(buf.write(file.string()));
    };
    write({"X", "Y", "Z"});
    EXPECT_EQ(error_of(file),
              file.string() + ": channels X, Y, Z; expected R, G, B and optionally A");
    write({"R", "G", "B", "Z"});
    EXPECT_NE(error_of(file).find("channels B, G, R, Z;"), std::string::npos) << error_of(file);
    write({"R", "G"});
    EXPECT_NE(error_of(file).find("channels G, R;"), std::string::npos);
    write({"R", "G", "B", "A"});
    const Image rgba = read_image(file);
    ASSERT_EQ(rgba.pixels.size(), 48u);
    for (const float v : rgba.pixels) EXPECT_EQ(v, 0.25f);
}

TEST(ImageIoTest, NonFiniteValuesAreReadAsStoredOrRefusedWhenAskedWithTheirPixel) {
    const test::TempDir dir;
    Image image(5, 3);
    image.pixels[image.index(2, 1) + 2] = std::numeric_limits<float>::quiet_NaN();
    image.pixels[image.index(4, 2) + 0] = std::numeric_limits<float>::infinity();
    const fs::path file = dir.path() / "nan.exr";
    write_image(image, file);
    EXPECT_TRUE(std::isnan(read_image(file).pixels[image.index(2, 1) + 2]));
    try {
        read_image(file, {.finite = true});
        ADD_FAILURE() << "read";
    } catch (const NonFinitePixel& e) {
        EXPECT_EQ(e.x, 2);
        EXPECT_EQ(e.y, 1);
        EXPECT_EQ(e.channel, 2);
        EXPECT_EQ(std::string(e.what()),
                  file.string() + ": pixel (2, 1) channel B is nan, expected a finite value");
    }
    image.pixels[image.index(2, 1) + 2] = 0;
    write_image(image, file);
    EXPECT_EQ(error_of(file, ImageLimits::exactly(5, 3)),
              file.string() + ": pixel (4, 2) channel R is inf, expected a finite value");
}

TEST(ImageIoTest, FilesThatAreNotRegularAreRefusedWithoutOpeningThem) {
    const test::TempDir dir;
    const fs::path fifo = dir.path() / "fifo.exr";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_THROW(read_image(fifo), NotRegularFile);  // opening it would wait for a writer
    EXPECT_EQ(error_of(fifo), fifo.string() + ": is a FIFO, expected a regular file");
    EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: is a character device, expected a regular file");
    EXPECT_EQ(error_of(dir.path()),
              dir.path().string() + ": is a directory, expected a regular file");
}

}  // namespace
}  // namespace cc
