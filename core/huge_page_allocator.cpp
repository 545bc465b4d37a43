#include "core/huge_page_allocator.h"

#include <sys/mman.h>

#include <cstdint>

namespace cc {
namespace {

constexpr std::size_t kHugePage = HugePageAllocator<char>::kHugePage;

std::size_t rounded(std::size_t bytes) {
    return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

}  // namespace

void* allocate_huge_pages(std::size_t bytes) {
    // Mapped with a huge page to spare, then trimmed to a 2 MB-aligned range: mmap aligns to
    // 4 KB only, and the kernel backs only aligned 2 MB ranges with huge pages.
    const std::size_t size = rounded(bytes), mapped = size + kHugePage;
    void* p = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > start) ::munmap(p, aligned - start);
    const std::uintptr_t end = start + mapped, used_end = aligned + size;
    if (end > used_end) ::munmap(reinterpret_cast<void*>(used_end), end - used_end);
    ::madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);  // advice: may be refused
    return reinterpret_cast<void*>(aligned);
}

void free_huge_pages(void* p, std::size_t bytes) {
    ::munmap(p, rounded(bytes));
}

}  // namespace cc
