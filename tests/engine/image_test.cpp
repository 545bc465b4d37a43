// Image storage: the cleared and the uninitialised constructors, on both sides of the size
// where buffers become huge-page aligned.
#include "image/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

namespace cc {
namespace {

TEST(ImageTest, ClearedImagesAreBlackAtEverySize) {
    for (const int size : {1, 7, 1024, 2048}) {
        const Image image(size, size);
        ASSERT_EQ(image.pixels.size(), static_cast<std::size_t>(size) * size * 3);
        EXPECT_TRUE(std::all_of(image.pixels.begin(), image.pixels.end(), [](float v) {
            return v == 0.f;
        })) << size;
    }
}

TEST(ImageTest, UninitialisedImagesHaveTheirSizeAndKeepWhatIsSet) {
    for (const int size : {3, 2048}) {
        Image image = Image::uninitialized(size, size + 1);
        EXPECT_EQ(image.width, size);
        EXPECT_EQ(image.height, size + 1);
        ASSERT_EQ(image.pixels.size(), static_cast<std::size_t>(size) * (size + 1) * 3);
        image.set(size - 1, size, {0.25, 0.5, 1});
        EXPECT_EQ(image.at(size - 1, size), (Rgb{0.25, 0.5, 1}));
    }
}

TEST(ImageTest, LargeBuffersAreHugePageAligned) {
    const Image image(2048, 2048);  // 48 MiB
    const auto address = reinterpret_cast<std::uintptr_t>(image.pixels.data());
    EXPECT_EQ(address % (std::uintptr_t{2} << 20), 0u);
    const Image copy = image;
    EXPECT_TRUE(copy.pixels == image.pixels);
}

}  // namespace
}  // namespace cc
