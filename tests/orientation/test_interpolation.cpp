// Slerp (shortest arc, constant speed), squad (C¹ through keyframes) and the notes' warning
// that interpolating fixed angles is a different rotation path.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/orientation/conversions.hpp>
#include <rasterpipe/orientation/interpolation.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::angleBetween;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;

namespace {

constexpr double kPi = std::numbers::pi;

// World-frame angular velocity of q(t) by a one-sided finite difference: 2 log(q(t+h) q(t)⁻¹) / h.
Vec3d angularVelocity(const QuaternionSpline<double>& spline, double t, double h) {
    return quaternionToExpmap(spline.evaluate(t + h) * inverse(spline.evaluate(t))) / h;
}

}  // namespace

TEST(Slerp, HandCasesAndShortestArc) {
    Quaterniond identity, z90 = quaternionFromAxisAngle(Vec3d{0, 0, 1}, kPi / 2);
    // Halfway from 0° to 90° about z is 45° about z.
    Quaterniond half = slerp(identity, z90, 0.5);
    AxisAngled aa = quaternionToAxisAngle(half);
    EXPECT_NEAR(aa.angle, kPi / 4, 1e-15);
    EXPECT_LT(maxDifference(aa.axis, Vec3d{0, 0, 1}), 1e-15);
    // Endpoints.
    EXPECT_LT(angleBetween(slerp(identity, z90, 0.0), identity), 1e-15);
    EXPECT_LT(angleBetween(slerp(identity, z90, 1.0), z90), 1e-15);
    // Shortest arc: 270° about z is −90°; halfway is −45°, not +135°.
    Quaterniond z270 = quaternionFromAxisAngle(Vec3d{0, 0, 1}, 1.5 * kPi);
    Vec3d r = quaternionToExpmap(slerp(identity, z270, 0.5));
    EXPECT_LT(maxDifference(r, Vec3d{0, 0, -kPi / 4}), 1e-15);
    // −q is the same rotation: slerp towards −b ends at the same place by the same arc.
    EXPECT_LT(angleBetween(slerp(identity, -z90, 0.5), half), 1e-15);
}

// Found by fuzz/fuzz_orient_batch ({"op": "slerp", "a": "quat:1,0,0,0", "b": "quat:-1,0,0,0",
// "t": 1e300}): between a rotation and itself (also as −q), extrapolating by any finite t stays
// at it; a·(1 − t) + b·t cancelled to the zero quaternion, and orient printed NaN.
TEST(Slerp, BetweenARotationAndItselfAnyFiniteTStaysThere) {
    Quaterniond q = quaternionFromAxisAngle(Vec3d{1, 2, 3} / std::sqrt(14.0), 0.7);
    for (const Quaterniond& other : {q, -q}) {
        for (double t : {1e300, -1e300, 1.7e308, 1e16, -3.5, 0.25}) {
            Quaterniond r = slerp(q, other, t);
            EXPECT_TRUE(std::isfinite(r.s) && std::isfinite(r.v.x) && std::isfinite(r.v.y) && std::isfinite(r.v.z)) << t;
            EXPECT_LT(angleBetween(r, q), 1e-15) << t;
        }
    }
}

TEST(Slerp, ConstantAngularSpeedAlongOneAxis) {
    RandomRotations random;
    for (int i = 0; i < 300; ++i) {
        Quaterniond a = random.quaternion(), b = random.quaternion();
        double total = angleBetween(a, b);
        Vec3d axis = quaternionToAxisAngle(b * inverse(a)).axis;
        for (double t : {0.1, 0.25, 0.5, 0.9}) {
            Quaterniond q = slerp(a, b, t);
            EXPECT_NEAR(length(q), 1.0, 1e-15);
            EXPECT_NEAR(angleBetween(a, q), t * total, 1e-12);
            if (total > 1e-3) {
                EXPECT_LT(maxDifference(quaternionToAxisAngle(q * inverse(a)).axis, axis), 1e-10);
            }
        }
        // Nearly equal quaternions: no 0/0.
        Quaterniond c = unit(a + Quaterniond{0, 1e-13, 0, 0});
        Quaterniond q = slerp(a, c, 0.5);
        EXPECT_TRUE(std::isfinite(q.s) && std::isfinite(q.v.x));
        EXPECT_LT(angleBetween(a, q), 1e-12);
    }
}

TEST(Squad, PassesThroughKeysAndIsSmoothAcrossThem) {
    RandomRotations random;
    std::vector<Quaterniond> keys = {Quaterniond{}};
    for (int i = 0; i < 5; ++i) keys.push_back(keys.back() * quaternionFromAxisAngle(random.unitVector(), 0.8));
    QuaternionSpline<double> spline(keys);
    for (std::size_t i = 0; i < keys.size(); ++i)
        EXPECT_LT(angleBetween(spline.evaluate(static_cast<double>(i)), keys[i]), 1e-14) << i;

    // At interior keys squad's angular velocity is continuous (left ≈ right derivative),
    // piecewise slerp's jumps. h = 1e-5: one-sided differences are accurate to O(h).
    const double h = 1e-5;
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        double t = static_cast<double>(i);
        Vec3d left = angularVelocity(spline, t - h, h), right = angularVelocity(spline, t, h);
        EXPECT_LT(maxDifference(left, right), 1e-3) << i;
        // Piecewise slerp: its velocities are the two segments' constant ones.
        Vec3d slerpLeft = quaternionToExpmap(keys[i] * inverse(keys[i - 1]));
        Vec3d slerpRight = quaternionToExpmap(keys[i + 1] * inverse(keys[i]));
        EXPECT_GT(maxDifference(slerpLeft, slerpRight), 0.1) << i;
    }
}

TEST(Interpolation, FixedAnglesTakeADifferentPath) {
    // From fixed-xyz (0, 0, 0) to (90, 90, 0) — the notes' "(0 90 0)" gimbal example's
    // neighbourhood: interpolating the angles does not follow the great arc.
    AxisOrder xyz{0, 1, 2};
    FixedAnglesd from{xyz, {0, 0, 0}}, to{xyz, {kPi / 2, kPi / 2, 0}};
    Quaterniond a = fixedAnglesToQuaternion(from), b = fixedAnglesToQuaternion(to);
    double worst = 0;
    for (double t : {0.25, 0.5, 0.75}) {
        Quaterniond byAngles = fixedAnglesToQuaternion(lerpFixedAngles(from, to, t));
        worst = std::max(worst, angleBetween(byAngles, slerp(a, b, t)));
    }
    EXPECT_GT(degrees(worst), 1.0);
    // The endpoints agree, so the difference is the path, not the ends.
    EXPECT_LT(angleBetween(fixedAnglesToQuaternion(lerpFixedAngles(from, to, 1.0)), b), 1e-15);
    // And the fixed-angle path's rotation axis (relative to the start) wanders; slerp's does not.
    Vec3d axisEarly = quaternionToAxisAngle(fixedAnglesToQuaternion(lerpFixedAngles(from, to, 0.1)) * inverse(a)).axis;
    Vec3d axisLate = quaternionToAxisAngle(fixedAnglesToQuaternion(lerpFixedAngles(from, to, 0.9)) * inverse(a)).axis;
    EXPECT_GT(maxDifference(axisEarly, axisLate), 0.05);
}
