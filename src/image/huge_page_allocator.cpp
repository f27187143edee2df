#include <rasterpipe/image/huge_page_allocator.hpp>

#include <sys/mman.h>

#include <cstdlib>
#include <mutex>
#include <new>

namespace rasterpipe {

namespace {

// x86-64's transparent huge page (PMD) size.
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
// Below this, rounding up to a whole huge page would waste more than the block itself.
constexpr std::size_t kSmallestHugePageBlock = std::size_t{1} << 20;

std::size_t roundUpToHugePages(std::size_t bytes) { return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes; }

// Released blocks kept for reuse (huge_page_allocator.hpp): a framebuffer's colour and depth,
// and those of a second size.
constexpr int kKeptHugePageBlocks = 4;
constexpr std::size_t kKeptHugePageBytes = std::size_t{512} << 20;

struct KeptBlocks {
    std::mutex mutex;
    void* blocks[kKeptHugePageBlocks] = {};
    std::size_t sizes[kKeptHugePageBlocks] = {};  // rounded; 0: empty
    std::size_t total = 0;
};

KeptBlocks& keptBlocks() {
    static KeptBlocks kept;  // never destroyed before the allocations that use it
    return kept;
}

}  // namespace

bool usesHugePageBlock(std::size_t bytes) { return bytes >= kSmallestHugePageBlock; }

void* allocateHugePageBlock(std::size_t bytes) {
    const std::size_t rounded = roundUpToHugePages(bytes);
    {
        KeptBlocks& kept = keptBlocks();
        std::lock_guard lock(kept.mutex);
        for (int i = 0; i < kKeptHugePageBlocks; ++i) {
            if (kept.sizes[i] != rounded) continue;
            kept.sizes[i] = 0;
            kept.total -= rounded;
            return kept.blocks[i];
        }
    }
    void* block = std::aligned_alloc(kHugePageBytes, rounded);
    if (!block) throw std::bad_alloc();
    // Advice only: where transparent huge pages are off, or the kernel has none free, the
    // block is ordinary memory and everything works the same, only slower to touch.
    madvise(block, rounded, MADV_HUGEPAGE);
    return block;
}

void releaseHugePageBlock(void* block, std::size_t bytes) {
    const std::size_t rounded = roundUpToHugePages(bytes);
    {
        KeptBlocks& kept = keptBlocks();
        std::lock_guard lock(kept.mutex);
        if (kept.total + rounded <= kKeptHugePageBytes) {
            for (int i = 0; i < kKeptHugePageBlocks; ++i) {
                if (kept.sizes[i] != 0) continue;
                kept.blocks[i] = block;
                kept.sizes[i] = rounded;
                kept.total += rounded;
                return;
            }
        }
    }
    std::free(block);
}

}  // namespace rasterpipe
