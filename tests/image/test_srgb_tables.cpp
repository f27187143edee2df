// The table forms of the sRGB transfer function (image/srgb_tables.hpp) against the formulas
// of image/srgb.hpp they replace: the same byte and the same float, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <rasterpipe/image/srgb.hpp>
#include <rasterpipe/image/srgb_tables.hpp>

using namespace rasterpipe;

namespace {

std::uint8_t byFormula(float x) { return quantizeUnorm8(encodeSrgb(x)); }

}  // namespace

// All 1,065,353,217 floats of [0, 1] (about 10 s): the exactness claim, not a sample of it.
TEST(SrgbTables, EncodeEqualsTheFormulaOnEveryFloatOfTheUnitInterval) {
    const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
    std::uint64_t mismatches = 0;
    for (std::uint32_t bits = 0; bits <= one; ++bits) {
        const float x = std::bit_cast<float>(bits);
        if (encodeSrgb8(x) != byFormula(x)) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0u);
}

TEST(SrgbTables, EncodeEqualsTheFormulaAroundEveryStep) {
    // Where the byte steps from k − 1 to k, every float within 64 ulps on either side.
    const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
    int steps = 0;
    for (std::uint32_t bits = 0; bits < one;) {
        // Walk by bisection to the next step, then check its neighbourhood.
        const std::uint8_t here = byFormula(std::bit_cast<float>(bits));
        std::uint32_t lo = bits, hi = one;
        if (byFormula(std::bit_cast<float>(hi)) == here) break;
        while (hi - lo > 1) {
            const std::uint32_t mid = lo + (hi - lo) / 2;
            (byFormula(std::bit_cast<float>(mid)) == here ? lo : hi) = mid;
        }
        for (std::uint32_t b = hi > 64 ? hi - 64 : 0; b <= hi + 64 && b <= one; ++b)
            ASSERT_EQ(encodeSrgb8(std::bit_cast<float>(b)), byFormula(std::bit_cast<float>(b))) << "float bits " << b;
        ++steps;
        bits = hi;
    }
    EXPECT_EQ(steps, 255);  // every byte value is reached, in order
}

TEST(SrgbTables, EncodeOfSpecialValuesIsTheFormulas) {
    const float values[] = {0.0f, -0.0f, -1.0f, 1.0f, 1.0000001f, 2.0f, std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::denorm_min(), 0.0031308f, 0.5f};
    for (float v : values) EXPECT_EQ(encodeSrgb8(v), byFormula(v)) << v;
    EXPECT_EQ(encodeSrgb8(1.0f), 255);
    EXPECT_EQ(encodeSrgb8(0.5f), 188);  // the sRGB value of linear ½
}

TEST(SrgbTables, DecodeEqualsTheFormulaForEveryByteAndOtherValues) {
    for (int k = 0; k < 256; ++k) {
        const float v = static_cast<float>(k) / 255.0f;
        const float expected = static_cast<float>(decodeSrgb(v));
        EXPECT_EQ(std::bit_cast<std::uint32_t>(decodeSrgbTexel(v)), std::bit_cast<std::uint32_t>(expected)) << k;
        // The same byte scaled another way (k · (1/255)) may be a neighbouring float: still exact.
        const float w = static_cast<float>(k) * (1.0f / 255.0f);
        EXPECT_EQ(std::bit_cast<std::uint32_t>(decodeSrgbTexel(w)),
                  std::bit_cast<std::uint32_t>(static_cast<float>(decodeSrgb(w))))
            << k;
    }
    const float others[] = {-0.0f, 0.123456f, 1.5f, -0.25f, 65535.0f / 65536.0f};
    for (float v : others)
        EXPECT_EQ(std::bit_cast<std::uint32_t>(decodeSrgbTexel(v)), std::bit_cast<std::uint32_t>(static_cast<float>(decodeSrgb(v))))
            << v;
}
