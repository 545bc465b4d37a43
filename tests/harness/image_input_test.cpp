// The images `compare` and `check --image` are given, through the command line: files that are
// not regular, headers over the limits (image/image_limits.h) refused before decoding with the
// process's peak memory measured, data windows and channels, non-finite pixels, option values.
// Each command runs with a deadline: one that blocks (a FIFO opened) fails instead of hanging.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "harness/compare/image_algorithms.h"
#include "image/image_io.h"
#include "temp_dir.h"

namespace cc {
namespace {

namespace fs = std::filesystem;

const fs::path kInputSource = CROSSCHECK_SOURCE_DIR;
const std::string kInputScene =
    (kInputSource / "scenes" / "lambert-point.json").string();  // 160x120
const std::string kReferences = (kInputSource / "references").string();

struct RunOutcome {
    int status = -1;  // the exit status; -1 when killed at the deadline
    std::string out, err;
    long max_rss_kb = 0;
};

std::string read_text(const fs::path& file) {
    std::string text;
    if (FILE* f = std::fopen(file.c_str(), "rb")) {
        char buf[4096];
        for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
        std::fclose(f);
    }
    return text;
}

// crosscheck with `args`, in `dir`, killed after 20 s.
RunOutcome crosscheck(const fs::path& dir, const std::vector<std::string>& args) {
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (::chdir(dir.c_str()) != 0) ::_exit(127);
        ::dup2(::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600), 1);
        ::dup2(::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600), 2);
        std::vector<char*> argv{const_cast<char*>(CROSSCHECK_BINARY)};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(CROSSCHECK_BINARY, argv.data());
        ::_exit(127);
    }
    RunOutcome r;
    int status = 0;
    rusage usage{};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (::wait4(pid, &status, WNOHANG, &usage) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::wait4(pid, &status, 0, &usage);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    r.max_rss_kb = usage.ru_maxrss;
    return r;
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

void oiiotool(const fs::path& dir, const std::string& args) {
    const std::string command = "cd '" + dir.string() + "' && oiiotool " + args;
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// A 160x120 image (the scene's size), 0.25 everywhere.
void write_plain(const fs::path& file, int width = 160, int height = 120) {
    Image image(width, height);
    for (float& v : image.pixels) v = 0.25f;
    write_image(image, file);
}

bool same_bits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

// compare's reader (OpenImageIO's ImageInput) and image_io's (OpenEXR, libpng) give the same
// bits for every committed reference and for a PNG and a half EXR: the header checks change no
// valid image.
TEST(ImageInput, BothReadersGiveTheSameBitsForValidImages) {
    int references = 0;
    for (const auto& renderer : fs::directory_iterator(kReferences)) {
        if (!renderer.is_directory()) continue;
        for (const auto& file : fs::directory_iterator(renderer.path())) {
            if (file.path().extension() != ".exr") continue;
            EXPECT_TRUE(
                same_bits(image_algorithms().read_any_image(file.path()), read_image(file.path())))
                << file.path();
            ++references;
        }
    }
    EXPECT_GT(references, 50);
    const test::TempDir dir;
    Image image(33, 7);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        image.pixels[i] = static_cast<float>(i % 301) / 300.f;
    }
    write_image(image, dir.path() / "a.png");
    EXPECT_TRUE(same_bits(image_algorithms().read_any_image(dir.path() / "a.png"),
                          read_image(dir.path() / "a.png")));
    write_image(image, dir.path() / "a.exr");
    oiiotool(dir.path(), "a.exr -d half -o half.exr");
    EXPECT_TRUE(same_bits(image_algorithms().read_any_image(dir.path() / "half.exr"),
                          read_image(dir.path() / "half.exr")));
}

TEST(ImageInput, FilesThatAreNotRegularEndCompareAndCheckAtOnce) {
    const test::TempDir dir;
    write_plain(dir.path() / "a.exr");
    ASSERT_EQ(::mkfifo((dir.path() / "fifo").c_str(), 0600), 0);
    fs::create_directory(dir.path() / "folder.exr");
    const struct {
        std::vector<std::string> args;
        int status;
        std::string message;
    } cases[] = {
        {{"compare", "fifo", "a.exr"}, 4, "fifo: is a FIFO, expected a regular file"},
        {{"compare", "a.exr", "fifo"}, 4, "fifo: is a FIFO, expected a regular file"},
        {{"compare", "/dev/zero", "a.exr"},
         4,
         "/dev/zero: is a character device, expected a regular file"},
        {{"compare", "a.exr", "folder.exr"},
         4,
         "folder.exr: is a directory, expected a regular file"},
        {{"check", "--image", "fifo", kInputScene, "--references", kReferences},
         2,
         "fifo: is a FIFO, expected a regular file"},
        {{"check", "--image", "/dev/zero", kInputScene, "--references", kReferences},
         2,
         "/dev/zero: is a character device"},
        {{"check", "--image", "folder.exr", kInputScene, "--references", kReferences},
         2,
         "folder.exr: is a directory"},
    };
    for (const auto& c : cases) {
        const RunOutcome r = crosscheck(dir.path(), c.args);
        EXPECT_EQ(r.status, c.status) << c.args[1] << " " << c.args[2] << "\n" << r.err;
        EXPECT_TRUE(has(r.err, c.message)) << r.err;
    }
}

TEST(ImageInput, AnExrBombIsRefusedFromItsHeaderWithLittleMemory) {
    const test::TempDir dir;
    // tests/images/data/bomb-12000x6000.exr (tests/CMakeLists.txt says how it is made).
    fs::copy_file(kInputSource / "tests" / "images" / "data" / "bomb-12000x6000.exr",
                  dir.path() / "bomb.exr");
    ASSERT_LT(fs::file_size(dir.path() / "bomb.exr"), 2'000'000u);  // 864 MB as float RGB

    const RunOutcome check = crosscheck(
        dir.path(), {"check", "--image", "bomb.exr", kInputScene, "--references", kReferences});
    EXPECT_EQ(check.status, 2) << check.err;
    EXPECT_TRUE(has(check.err, "bomb.exr: the image under test is 12000x6000, the scene's image (" +
                                   kInputScene + " /image) is 160x120"))
        << check.err;
    EXPECT_LT(check.max_rss_kb, 64'000);

    const RunOutcome compare = crosscheck(dir.path(), {"compare", "bomb.exr", "bomb.exr"});
    EXPECT_EQ(compare.status, 4) << compare.err;
    EXPECT_TRUE(has(compare.err,
                    "bomb.exr: the image is 12000x6000, over the limit of 16384 per "
                    "side and 33554432 pixels (not decoded)"))
        << compare.err;
    // OpenImageIO's libraries alone take about 140 MB; the pixels would take 864 MB more.
    EXPECT_LT(compare.max_rss_kb, 400'000);

    const RunOutcome renderer = crosscheck(
        dir.path(), {"check", kInputScene, "--references", kReferences, "--renderer-command",
                     "cp '" + (dir.path() / "bomb.exr").string() + "' {out} # {scene}"});
    EXPECT_EQ(renderer.status, 1) << renderer.err;
    // Told from the header: its size is not the scene's.
    EXPECT_TRUE(has(renderer.err,
                    "the renderer under test wrote a 12000x6000 image; the scene's image is "
                    "160x120"))
        << renderer.err;
    EXPECT_LT(renderer.max_rss_kb, 64'000);
}

TEST(ImageInput, AnImageUnderTestOfAnotherSizeIsNamedAsSuch) {
    const test::TempDir dir;
    write_plain(dir.path() / "small.exr", 8, 4);
    const RunOutcome r = crosscheck(
        dir.path(), {"check", "--image", "small.exr", kInputScene, "--references", kReferences});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(has(r.err, "small.exr: the image under test is 8x4, the scene's image (" +
                               kInputScene +
                               " /image) is 160x120; check an image rendered at the scene's size"))
        << r.err;
    EXPECT_FALSE(has(r.err, "regenerate")) << r.err;
}

TEST(ImageInput, DataWindowsAndChannelsOtherThanRgbAreRefusedByBothReaders) {
    const test::TempDir dir;
    write_plain(dir.path() / "a.exr");
    oiiotool(dir.path(),
             "--pattern constant:color=1,1,1 160x120 3 -d float --origin +100+100 "
             "--fullsize 260x220+0+0 -o window.exr");
    oiiotool(dir.path(), "a.exr --chnames X,Y,Z -o xyz.exr");
    const std::string window =
        "window.exr: the data window is 160x120 from (100, 100), the display window 260x220 from "
        "(0, 0); expected both the same, from (0, 0)";
    const std::string xyz = "xyz.exr: channels X, Y, Z; expected R, G, B and optionally A";
    RunOutcome r = crosscheck(dir.path(), {"compare", "window.exr", "a.exr"});
    EXPECT_EQ(r.status, 4);
    EXPECT_TRUE(has(r.err, window)) << r.err;
    r = crosscheck(dir.path(), {"compare", "a.exr", "xyz.exr"});
    EXPECT_EQ(r.status, 4);
    EXPECT_TRUE(has(r.err, xyz)) << r.err;
    r = crosscheck(dir.path(),
                   {"check", "--image", "window.exr", kInputScene, "--references", kReferences});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(has(r.err, window)) << r.err;
    r = crosscheck(dir.path(),
                   {"check", "--image", "xyz.exr", kInputScene, "--references", kReferences});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(has(r.err, xyz)) << r.err;
    // An RGBA image is read: its R, G, B compared.
    oiiotool(dir.path(), "a.exr --ch R,G,B,A=1.0 -o rgba.exr");
    r = crosscheck(dir.path(), {"compare", "rgba.exr", "a.exr", "--fail", "0"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
}

TEST(ImageInput, ANonFiniteValueFailsCompareInEitherImageAndCheck) {
    const test::TempDir dir;
    Image image(160, 120);
    image.pixels[image.index(7, 5) + 2] = std::numeric_limits<float>::quiet_NaN();
    write_image(image, dir.path() / "nan.exr");
    image.pixels[image.index(7, 5) + 2] = 0;
    image.pixels[image.index(3, 9) + 1] = std::numeric_limits<float>::infinity();
    write_image(image, dir.path() / "inf.exr");
    oiiotool(dir.path(), "--pattern constant:color=nan,0,0 160x120 3 -d half -o nan-half.exr");
    write_plain(dir.path() / "a.exr");
    const struct {
        std::string a, b, message;
    } cases[] = {
        {"nan.exr", "nan.exr", "nan.exr: pixel (7, 5) channel B is nan"},
        {"inf.exr", "inf.exr", "inf.exr: pixel (3, 9) channel G is inf"},
        {"a.exr", "nan.exr", "nan.exr: pixel (7, 5) channel B is nan"},
        {"nan-half.exr", "a.exr", "nan-half.exr: pixel (0, 0) channel R is nan"},
    };
    for (const auto& c : cases) {
        const RunOutcome r = crosscheck(dir.path(), {"compare", c.a, c.b});
        EXPECT_EQ(r.status, 2) << c.a << " " << c.b;
        EXPECT_TRUE(has(r.out, c.message + ", expected a finite value\nFAILURE\n")) << r.out;
    }
    const RunOutcome check = crosscheck(
        dir.path(), {"check", "--image", "inf.exr", kInputScene, "--references", kReferences});
    EXPECT_EQ(check.status, 1) << check.err;
    EXPECT_TRUE(has(check.out,
                    "the image under test fails: inf.exr: pixel (3, 9) channel G is "
                    "inf, expected a finite value"))
        << check.out;
    const RunOutcome renderer = crosscheck(
        dir.path(), {"check", kInputScene, "--references", kReferences, "--renderer-command",
                     "cp '" + (dir.path() / "nan.exr").string() + "' {out} # {scene}"});
    EXPECT_EQ(renderer.status, 1);
    EXPECT_TRUE(has(renderer.err, "pixel (7, 5) channel B is nan")) << renderer.err;
}

TEST(ImageInput, ThresholdsPercentagesAndLobeParametersOutOfRangeAreBadInput) {
    const test::TempDir dir;
    write_plain(dir.path() / "a.exr");
    const struct {
        std::string option, value, range;
    } compare_cases[] = {
        {"--fail", "-1", "a finite number >= 0"},
        {"--fail", "nan", "a finite number >= 0"},
        {"--fail", "inf", "a finite number >= 0"},
        {"--hard-fail", "-0.5", "a finite number >= 0"},
        {"--warn", "nan", "a finite number >= 0"},
        {"--hard-warn", "-1e-9", "a finite number >= 0"},
        {"--fail-percent", "101", "a finite number in [0, 100]"},
        {"--fail-percent", "nan", "a finite number in [0, 100]"},
        {"--warn-percent", "-1", "a finite number in [0, 100]"},
        {"--allow-failures", "-1", "an integer >= 0"},
    };
    for (const auto& c : compare_cases) {
        const RunOutcome r =
            crosscheck(dir.path(), {"compare", "a.exr", "a.exr", c.option, c.value});
        EXPECT_EQ(r.status, 2) << c.option << " " << c.value;
        EXPECT_TRUE(has(r.err, c.option + ": got " + c.value + ", expected " + c.range)) << r.err;
    }
    const RunOutcome ok = crosscheck(dir.path(), {"compare", "a.exr", "a.exr", "--fail", "0",
                                                  "--fail-percent", "100", "--hard-fail", "1e30"});
    EXPECT_EQ(ok.status, 0) << ok.err;
    const struct {
        std::string option, value, range;
    } tabulate_cases[] = {
        {"--roughness", "nan", "a finite number in [0, 1]"},
        {"--roughness", "inf", "a finite number in [0, 1]"},
        {"--roughness", "-0.5", "a finite number in [0, 1]"},
        {"--alpha", "nan", "a finite number in [0.0001, 1]"},
        {"--alpha", "inf", "a finite number in [0.0001, 1]"},
        {"--alpha", "-1", "a finite number in [0.0001, 1]"},
    };
    for (const auto& c : tabulate_cases) {
        const RunOutcome r = crosscheck(
            dir.path(), {"tabulate", "ggx", c.option, c.value, "-o", "t.bin", "--bound", "b.bin"});
        EXPECT_EQ(r.status, 2) << c.option << " " << c.value;
        EXPECT_TRUE(has(r.err, c.option + ": got " + c.value + ", expected " + c.range)) << r.err;
        EXPECT_FALSE(fs::exists(dir.path() / "t.bin"));
    }
}

}  // namespace
}  // namespace cc
