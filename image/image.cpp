#include "image/image.h"

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace cc {

void* allocate_pixels(std::size_t bytes) {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    if (bytes < 2 * kHugePage) {
        if (void* p = std::malloc(bytes > 0 ? bytes : 1)) return p;
        throw std::bad_alloc();
    }
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
    // Advice only: where the kernel has no huge pages to give, the buffer is ordinary memory.
    (void)::madvise(p, rounded, MADV_HUGEPAGE);
    return p;
}

void free_pixels(void* p) noexcept {
    std::free(p);
}

}  // namespace cc
