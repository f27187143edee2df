// The tone mappers against values worked out from their definitions.
#include <gtest/gtest.h>

#include <rasterpipe/image/tone_mapping.hpp>

using namespace rasterpipe;

// none: the identity (the encoder clamps later); exposure scales by 2^EV first.
TEST(ToneMapping, NoneIsTheIdentityAndExposureScales) {
    EXPECT_EQ(toneMap({0.3f, 1.7f, 0}, ToneMapper::None), (Vec3f{0.3f, 1.7f, 0}));
    LinearImage image{1, 1, {}};
    image.pixels.push_back({0.25f, 0.5f, 2, 0.5f});
    toneMapImage(image, ToneMapper::None, 1);
    EXPECT_EQ(image.pixels[0], (Vec4f{0.5f, 1, 4, 0.5f}));  // alpha untouched
}

// Khronos PBR Neutral: below the toe (min channel < 0.08) the offset is x − 6.25 x²; above it
// 0.04; a peak below 0.76 is left there; a grey of 1 maps to its shoulder
// 1 − 0.24² / (0.96 + 0.24 − 0.76) = 0.869091, a grey of 0.5 to 0.46 exactly.
TEST(ToneMapping, PbrNeutralMatchesItsDefinition) {
    Vec3f grey = toneMap({0.5f, 0.5f, 0.5f}, ToneMapper::PbrNeutral);
    EXPECT_NEAR(grey.x, 0.46f, 1e-6);
    Vec3f white = toneMap({1, 1, 1}, ToneMapper::PbrNeutral);
    EXPECT_NEAR(white.x, 1 - 0.24 * 0.24 / (0.96 + 0.24 - 0.76), 1e-6);
    Vec3f dark = toneMap({0.05f, 0.2f, 0.3f}, ToneMapper::PbrNeutral);
    double offset = 0.05 - 6.25 * 0.05 * 0.05;
    EXPECT_NEAR(dark.y, 0.2 - offset, 1e-6);
    // Very bright light approaches white, never exceeds it.
    Vec3f bright = toneMap({100, 50, 10}, ToneMapper::PbrNeutral);
    EXPECT_LE(bright.x, 1.0f);
    EXPECT_GT(bright.x, 0.99f);
}

// ACES (Hill): black stays black (RRT+ODT fit at 0 is −0.000090537/0.238081 → clamped 0),
// output within [0, 1], monotonic on greys, and mid-grey 0.18 lands near 0.18 (Hill's fit
// maps 0.18 to ≈ 0.17…0.19 without the exposure boost).
TEST(ToneMapping, AcesHillIsBoundedAndMonotonic) {
    EXPECT_EQ(toneMap({0, 0, 0}, ToneMapper::Aces).x, 0.0f);
    float previous = 0;
    for (float x = 0.01f; x < 100; x *= 1.5f) {
        Vec3f c = toneMap({x, x, x}, ToneMapper::Aces);
        EXPECT_GE(c.x, previous);
        EXPECT_LE(c.x, 1.0f);
        previous = c.x;
    }
    float mid = toneMap({0.18f, 0.18f, 0.18f}, ToneMapper::Aces).y;
    EXPECT_GT(mid, 0.1f);
    EXPECT_LT(mid, 0.25f);
}

// AgX: the log encoding puts 0.18 · 2^k … at (log2 x + 12.47393) / 16.5; a grey of
// 2^−12.47393 (the bottom of the range) maps through the polynomial's value at 0, −0.00232,
// clamped to 0; greys stay grey-ish (the inset and outset matrices have equal row sums
// within 1e-3), and the result rises with the input.
TEST(ToneMapping, AgxMatchesItsDefinition) {
    EXPECT_EQ(toneMap({1e-6f, 1e-6f, 1e-6f}, ToneMapper::Agx).x, 0.0f);
    Vec3f grey = toneMap({0.18f, 0.18f, 0.18f}, ToneMapper::Agx);
    EXPECT_NEAR(grey.x, grey.y, 1e-3);
    EXPECT_NEAR(grey.y, grey.z, 1e-3);
    float previous = 0;
    for (float x = 0.001f; x < 16; x *= 1.5f) {
        float y = toneMap({x, x, x}, ToneMapper::Agx).y;
        EXPECT_GE(y, previous);
        previous = y;
    }
    EXPECT_LE(previous, 1.05f);
}
