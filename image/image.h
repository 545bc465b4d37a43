// A linear RGB float image, row 0 at the top.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "core/vec3.h"

namespace cc {

// Pixel storage. A value-less construct() leaves a float uninitialised, so a renderer that
// writes every pixel need not clear tens of megabytes first. Buffers of 4 MiB and more are
// 2 MiB-aligned and advised as transparent huge pages (madvise(2)), so touching them takes one
// page fault per 2 MiB rather than per 4 KiB: at 2048² that was a third of the frame.
void* allocate_pixels(std::size_t bytes);
void free_pixels(void* p) noexcept;

template <typename T>
struct PixelAllocator {
    using value_type = T;
    template <typename U>
    struct rebind {
        using other = PixelAllocator<U>;
    };
    PixelAllocator() = default;
    template <typename U>
    PixelAllocator(const PixelAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(allocate_pixels(n * sizeof(T))); }
    void deallocate(T* p, std::size_t) noexcept { free_pixels(p); }
    template <typename U>
    bool operator==(const PixelAllocator<U>&) const noexcept {
        return true;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0) {
            ::new (static_cast<void*>(p)) U;
        } else {
            ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
        }
    }
};

struct Image {
    int width = 0;
    int height = 0;
    std::vector<float, PixelAllocator<float>> pixels;  // RGB interleaved, width·height·3

    Image() = default;
    // Every pixel black.
    Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 0.f) {}
    // Pixels left unset, for a writer that sets every one of them.
    static Image uninitialized(int w, int h) {
        Image image;
        image.width = w;
        image.height = h;
        image.pixels.resize(static_cast<std::size_t>(w) * h * 3);
        return image;
    }

    std::size_t index(int x, int y) const { return (static_cast<std::size_t>(y) * width + x) * 3; }
    Rgb at(int x, int y) const {
        const std::size_t i = index(x, y);
        return {pixels[i], pixels[i + 1], pixels[i + 2]};
    }
    void set(int x, int y, const Rgb& c) {
        const std::size_t i = index(x, y);
        pixels[i] = static_cast<float>(c.r);
        pixels[i + 1] = static_cast<float>(c.g);
        pixels[i + 2] = static_cast<float>(c.b);
    }
};

}  // namespace cc
