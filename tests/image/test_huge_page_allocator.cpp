// HugePageAllocator (image/huge_page_allocator.hpp): blocks of 1 MiB or more are 2 MiB-aligned
// and usable to their last element; smaller ones come from std::allocator. Whether the kernel
// really backs a block with huge pages is a matter of speed (bench/measure-startup), not
// asserted here.
#include <cstdint>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include <rasterpipe/image/huge_page_allocator.hpp>

namespace rasterpipe {
namespace {

constexpr std::uintptr_t kTwoMiB = std::uintptr_t{2} << 20;

TEST(HugePageAllocator, LargeBlocksAreHugePageAlignedAndHoldTheirValues) {
    for (std::size_t count : {std::size_t{1} << 18, (std::size_t{3} << 19) + 7, std::size_t{5} << 20}) {
        SCOPED_TRACE(count);
        std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> values(count);
        EXPECT_TRUE(usesHugePageBlock(count * sizeof(std::uint32_t)));
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(values.data()) % kTwoMiB, 0u);
        std::iota(values.begin(), values.end(), 0u);
        std::uint64_t sum = std::accumulate(values.begin(), values.end(), std::uint64_t{0});
        EXPECT_EQ(sum, static_cast<std::uint64_t>(count) * (count - 1) / 2);  // Gauss: every element kept
    }
}

TEST(HugePageAllocator, SmallBlocksAreOrdinaryAndGrowingCrossesOver) {
    EXPECT_FALSE(usesHugePageBlock((std::size_t{1} << 20) - 1));
    EXPECT_TRUE(usesHugePageBlock(std::size_t{1} << 20));
    std::vector<float, HugePageAllocator<float>> values;
    for (int i = 0; i < (1 << 20); ++i) values.push_back(static_cast<float>(i));  // reallocates across 1 MiB
    EXPECT_EQ(values[12345], 12345.0f);
    EXPECT_EQ(values.back(), static_cast<float>((1 << 20) - 1));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(values.data()) % kTwoMiB, 0u);
}

// A released block is handed to the next allocation of the same rounded size (no fresh pages
// to fault in), and only to that: a block of another size is a new one. Two blocks alive at
// once never share memory.
TEST(HugePageAllocator, ReleasedBlocksAreReusedForTheSameSizeOnly) {
    constexpr std::size_t kBytes = std::size_t{6} << 20;
    void* first = allocateHugePageBlock(kBytes);
    releaseHugePageBlock(first, kBytes);
    void* again = allocateHugePageBlock(kBytes - 1000);  // rounds up to the same 6 MiB
    EXPECT_EQ(again, first);
    void* other = allocateHugePageBlock(kBytes);  // `again` is alive: not the same block
    EXPECT_NE(other, again);
    void* larger = allocateHugePageBlock(kBytes * 2);
    EXPECT_NE(larger, again);
    EXPECT_NE(larger, other);
    releaseHugePageBlock(again, kBytes);
    releaseHugePageBlock(other, kBytes);
    releaseHugePageBlock(larger, kBytes * 2);
}

}  // namespace
}  // namespace rasterpipe
