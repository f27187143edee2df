// PositionCurve: hand-computed values of each kind, C¹ of Catmull-Rom at keys in time even
// for uneven key spacing, clamping outside the keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <rasterpipe/animation/position_curve.hpp>

using namespace rasterpipe;

namespace {

double maxDifference(Vec3d a, Vec3d b) { return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)}); }

}  // namespace

TEST(PositionCurve, LinearHandValuesAndClamping) {
    PositionCurve c(CurveKind::Linear, {1, 3}, {{0, 0, 0}, {4, 2, -2}});
    EXPECT_LT(maxDifference(c.position(2), Vec3d{2, 1, -1}), 1e-15);
    EXPECT_LT(maxDifference(c.position(1.5), Vec3d{1, 0.5, -0.5}), 1e-15);
    EXPECT_LT(maxDifference(c.velocity(2), Vec3d{2, 1, -1}), 1e-15);
    EXPECT_EQ(c.position(-5), (Vec3d{0, 0, 0}));
    EXPECT_EQ(c.position(9), (Vec3d{4, 2, -2}));
}

TEST(PositionCurve, CatmullRomThroughKeysWithCentralTangents) {
    // Keys (0,0), (1,1), (2,0) at t = 0, 1, 2. Tangent at key 1: (p2 − p0)/2 = (1, 0);
    // at key 0 (one-sided): (1, 1). Hermite at u = ½ on segment 0:
    // h00 = h01 = ½, h10 = ⅛, h11 = −⅛: ½·0 + ½·(1,1) + ⅛(1,1) − ⅛(1,0) = (0.5, 0.625).
    PositionCurve c(CurveKind::CatmullRom, {0, 1, 2}, {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
    EXPECT_LT(maxDifference(c.position(1), Vec3d{1, 1, 0}), 1e-15);
    EXPECT_LT(maxDifference(c.position(0.5), Vec3d{0.5, 0.625, 0}), 1e-15);
    EXPECT_LT(maxDifference(c.velocity(1), Vec3d{1, 0, 0}), 1e-14);
}

TEST(PositionCurve, CatmullRomIsC1InTimeAtUnevenKeys) {
    PositionCurve c(CurveKind::CatmullRom, {0, 0.5, 2, 2.25, 4},
                    {{0, 0, 0}, {1, 2, 0}, {3, -1, 1}, {3.5, 0, 2}, {5, 5, 5}});
    const double h = 1e-7;
    for (double t : {0.5, 2.0, 2.25}) {
        // One-sided difference quotients from both sides agree to O(h) (C¹), and the value
        // is continuous.
        Vec3d left = (c.position(t) - c.position(t - h)) / h, right = (c.position(t + h) - c.position(t)) / h;
        EXPECT_LT(maxDifference(left, right), 1e-4) << t;
        EXPECT_LT(maxDifference(c.position(t - 1e-12), c.position(t + 1e-12)), 1e-9) << t;
    }
}

TEST(PositionCurve, BezierByDeCasteljau) {
    // Control points (0,0), (0,1), (1,1), (1,0): at u = ½ the Bernstein weights are
    // ⅛, ⅜, ⅜, ⅛ → (0.5, 0.75). Derivative at u = 0: 3 (b1 − b0) per unit u = (0, 3) over a
    // segment of 2 s: (0, 1.5) per second.
    PositionCurve c(CurveKind::Bezier, {0, 2}, {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}});
    EXPECT_LT(maxDifference(c.position(1), Vec3d{0.5, 0.75, 0}), 1e-15);
    EXPECT_LT(maxDifference(c.velocity(0), Vec3d{0, 1.5, 0}), 1e-15);
    EXPECT_THROW(PositionCurve(CurveKind::Bezier, {0, 1, 2}, {{0, 0, 0}, {1, 1, 1}}), std::invalid_argument);
    EXPECT_THROW(PositionCurve(CurveKind::Linear, {0, 0}, {{0, 0, 0}, {1, 1, 1}}), std::invalid_argument);
}
