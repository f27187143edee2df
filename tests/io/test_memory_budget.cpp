// The memory budget (io/memory_budget.hpp).
#include <cstdint>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/memory_budget.hpp>

namespace rasterpipe {
namespace {

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();

TEST(MemoryBudget, ByteArithmeticSaturates) {
    EXPECT_EQ(multiplyBytes(1u << 20, 1u << 20), std::uint64_t{1} << 40);
    EXPECT_EQ(multiplyBytes(std::uint64_t{1} << 40, std::uint64_t{1} << 40), kMax);
    EXPECT_EQ(multiplyBytes(0, kMax), 0u);
    EXPECT_EQ(addBytes(kMax - 1, 2), kMax);
}

TEST(MemoryBudget, ParsesSizes) {
    EXPECT_EQ(parseByteSize("--max-memory", "512M"), std::uint64_t{512} << 20);
    EXPECT_EQ(parseByteSize("--max-memory", "2GiB"), std::uint64_t{2} << 30);
    EXPECT_EQ(parseByteSize("--max-memory", "1.5g"), std::uint64_t{3} << 29);
    EXPECT_EQ(parseByteSize("--max-memory", "4096"), 4096u);
    EXPECT_EQ(parseByteSize("--max-memory", "1T"), std::uint64_t{1} << 40);
    for (const char* bad : {"", "abc", "-1G", "1Q", "1GG", "0", "nan", "1e30"}) {
        EXPECT_THROW(parseByteSize("--max-memory", bad), InputError) << bad;
    }
}

TEST(MemoryBudget, RequireAndChargeCountAgainstTheLimit) {
    MemoryBudget budget(1000);
    budget.charge(600, "buffers[0]", "a.gltf", "buffers[0]");
    EXPECT_NO_THROW(budget.require(400, "x", "a.gltf", ""));
    EXPECT_EQ(budget.charged(), 600u);  // require keeps nothing
    try {
        budget.require(401, "the framebuffer", "a.gltf", "");
        FAIL();
    } catch (const InputError& error) {
        std::string message = error.what();
        EXPECT_NE(message.find("the framebuffer needs 401 bytes beside the 600 bytes already loaded"), std::string::npos) << message;
        EXPECT_NE(message.find("memory limit of 1000 bytes"), std::string::npos) << message;
        EXPECT_NE(message.find("--max-memory"), std::string::npos) << message;
    }
    EXPECT_THROW(budget.require(kMax, "x", "a", ""), InputError);
    EXPECT_EQ(formatBytes(std::uint64_t{3} << 29), "1.50 GiB");
    EXPECT_GT(defaultMemoryLimit(), std::uint64_t{64} << 20);
}

}  // namespace
}  // namespace rasterpipe
