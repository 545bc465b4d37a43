// An allocator for large buffers that are filled whole (a MERL table: 35 MB): each allocation of
// at least 2 MB is mapped on its own, aligned to 2 MB and advised for transparent huge pages
// (madvise MADV_HUGEPAGE), so its first touch costs one page fault per 2 MB instead of one per
// 4 KB (docs/performance.md §9.2). Where the kernel gives no huge pages the advice is ignored and
// the buffer has ordinary pages; smaller allocations are ordinary heap memory.
#pragma once

#include <cstddef>
#include <new>

namespace cc {

void* allocate_huge_pages(std::size_t bytes);  // throws std::bad_alloc
void free_huge_pages(void* p, std::size_t bytes);

template <typename T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t kHugePage = std::size_t{2} << 20;

    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT: rebinding, as std::allocator

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
        return static_cast<T*>(allocate_huge_pages(bytes));
    }
    void deallocate(T* p, std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) {
            ::operator delete(p);
        } else {
            free_huge_pages(p, bytes);
        }
    }
    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }
};

}  // namespace cc
