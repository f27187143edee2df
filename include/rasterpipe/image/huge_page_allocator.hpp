// An allocator for a render's large per-sample buffers (the framebuffer): a block of 1 MiB
// or more is 2 MiB-aligned, rounded up to whole 2 MiB and marked MADV_HUGEPAGE, so that
// Linux backs it with transparent huge pages (when they are enabled, "madvise" or
// "always"), and first touching it costs one page fault per 2 MiB instead of one per 4 KiB.
//
// Why: first-touch page faults are what a small render mostly pays for. On the 2-core VM
// this project is measured on, a fault costs 15–35 µs, and a 256×256 render with 4 samples
// touches 5 MiB of framebuffer — 1,300 faults, 20–40 ms, more than everything else in the
// process (docs/performance.md, "Start-up").
//
// Reuse: a released block is kept (up to kKeptHugePageBlocks of them, kKeptHugePageBytes in
// all) and handed to the next allocation of the same rounded size, so that a program that
// renders frame after frame (bench, a sequence) pays the kernel for zeroed pages once, not per
// frame. At 1920×1080 the framebuffer's 41 MB cost 10–15 ms of page clearing per frame here.
//
// Not here: smaller blocks (std::allocator), returning kept blocks to the system before exit.
#pragma once

#include <cstddef>
#include <memory>

namespace rasterpipe {

// The untyped blocks behind HugePageAllocator. Throws std::bad_alloc.
void* allocateHugePageBlock(std::size_t bytes);
void releaseHugePageBlock(void* block, std::size_t bytes);
bool usesHugePageBlock(std::size_t bytes);  // bytes ≥ 1 MiB

template <class T>
struct HugePageAllocator {
    using value_type = T;

    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n) {
        if (!usesHugePageBlock(n * sizeof(T))) return std::allocator<T>().allocate(n);
        return static_cast<T*>(allocateHugePageBlock(n * sizeof(T)));
    }
    void deallocate(T* block, std::size_t n) {
        if (!usesHugePageBlock(n * sizeof(T))) return std::allocator<T>().deallocate(block, n);
        releaseHugePageBlock(block, n * sizeof(T));
    }

    template <class U>
    bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }
};

}  // namespace rasterpipe
