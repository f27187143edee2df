#include <rasterpipe/image/huge_page_allocator.hpp>

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace rasterpipe {

namespace {

// x86-64's transparent huge page (PMD) size.
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
// Below this, rounding up to a whole huge page would waste more than the block itself.
constexpr std::size_t kSmallestHugePageBlock = std::size_t{1} << 20;

std::size_t roundUpToHugePages(std::size_t bytes) { return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes; }

}  // namespace

bool usesHugePageBlock(std::size_t bytes) { return bytes >= kSmallestHugePageBlock; }

void* allocateHugePageBlock(std::size_t bytes) {
    const std::size_t rounded = roundUpToHugePages(bytes);
    void* block = std::aligned_alloc(kHugePageBytes, rounded);
    if (!block) throw std::bad_alloc();
    // Advice only: where transparent huge pages are off, or the kernel has none free, the
    // block is ordinary memory and everything works the same, only slower to touch.
    madvise(block, rounded, MADV_HUGEPAGE);
    return block;
}

void releaseHugePageBlock(void* block, std::size_t) { std::free(block); }

}  // namespace rasterpipe
