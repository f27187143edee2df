// glTF sampler semantics (§3.11, Appendix C) against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <rasterpipe/animation/keyframe_sampler.hpp>

using namespace rasterpipe;

namespace {

double sampleScalar(const KeyframeSampler& s, double t) {
    double v = 0;
    sampleKeyframes(s, t, &v);
    return v;
}

}  // namespace

TEST(KeyframeSampler, StepHoldsTheLastKeyAtOrBefore) {
    KeyframeSampler s{KeyframeInterpolation::Step, {0, 1, 2}, 1, {10, 20, 30}, false};
    EXPECT_EQ(sampleScalar(s, 0.99), 10);
    EXPECT_EQ(sampleScalar(s, 1.0), 20);
    EXPECT_EQ(sampleScalar(s, 1.7), 20);
    EXPECT_EQ(sampleScalar(s, -1), 10);  // clamped before the first key
    EXPECT_EQ(sampleScalar(s, 5), 30);   // and after the last
}

TEST(KeyframeSampler, LinearOnVectors) {
    KeyframeSampler s{KeyframeInterpolation::Linear, {0, 1, 2}, 2, {10, 0, 20, 4, 30, -4}, false};
    double v[2];
    sampleKeyframes(s, 1.25, v);
    EXPECT_DOUBLE_EQ(v[0], 22.5);
    EXPECT_DOUBLE_EQ(v[1], 2.0);
    sampleKeyframes(s, 7, v);
    EXPECT_EQ(v[0], 30);
    EXPECT_EQ(v[1], -4);
}

TEST(KeyframeSampler, LinearRotationIsSlerpOnTheShorterArc) {
    const double h = std::sin(std::numbers::pi / 4), c = std::cos(std::numbers::pi / 4);
    // 0° → 90° about z, the second key stored as −q (the same rotation): halfway is +45°.
    KeyframeSampler s{KeyframeInterpolation::Linear, {0, 2}, 4, {0, 0, 0, 1, 0, 0, -h, -c}, true};
    double q[4];
    sampleKeyframes(s, 1.0, q);
    double s45 = std::sin(std::numbers::pi / 8), c45 = std::cos(std::numbers::pi / 8);
    // Either sign is the same rotation; the shorter arc keeps w > 0 from the first key.
    EXPECT_NEAR(q[0], 0, 1e-15);
    EXPECT_NEAR(q[1], 0, 1e-15);
    EXPECT_NEAR(q[2], s45, 1e-15);
    EXPECT_NEAR(q[3], c45, 1e-15);
}

TEST(KeyframeSampler, CubicSplineScalesTangentsByTheKeyInterval) {
    // Keys at t = 0 and 2: (in, value, out) = (0, 1, 3) and (−1, 2, 0). At t = 0.5, u = ¼:
    // h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = −0.046875, tᵈ = 2:
    // 0.84375·1 + 0.140625·2·3 + 0.15625·2 + (−0.046875)·2·(−1) = 2.09375.
    KeyframeSampler s{KeyframeInterpolation::CubicSpline, {0, 2}, 1, {0, 1, 3, -1, 2, 0}, false};
    EXPECT_NEAR(sampleScalar(s, 0.5), 2.09375, 1e-15);
    EXPECT_EQ(sampleScalar(s, 0), 1);
    EXPECT_EQ(sampleScalar(s, 2), 2);
    // Clamping takes the value, never a tangent.
    EXPECT_EQ(sampleScalar(s, -3), 1);
    EXPECT_EQ(sampleScalar(s, 9), 2);
}

TEST(KeyframeSampler, CubicSplineRotationIsNormalized) {
    // 0 → 90° about y with out/in tangents (0, 0.5, 0, 0) over tᵈ = 2; at t = 0.5 (u = ¼)
    // y = 0.140625·2·0.5 + 0.15625·sin45° − 0.046875·2·0.5, w = 0.84375 + 0.15625·cos45°.
    const double r = std::sqrt(0.5);
    KeyframeSampler s{KeyframeInterpolation::CubicSpline, {0, 2}, 4,
                      {0, 0, 0, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 0, 0.5, 0, 0, 0, r, 0, r, 0, 0, 0, 0}, true};
    double q[4];
    sampleKeyframes(s, 0.5, q);
    double y = 0.140625 + 0.15625 * r - 0.046875, w = 0.84375 + 0.15625 * r, len = std::hypot(y, w);
    EXPECT_NEAR(q[1], y / len, 1e-15);
    EXPECT_NEAR(q[3], w / len, 1e-15);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
}
