// The naive per-representation interpolations against slerp, and slerp's own contract:
// exact endpoints, unit length, equal steps in t give equal angles, the shorter arc.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/orientation/conversions.hpp>
#include <rasterpipe/orientation/interpolation.hpp>
#include <rasterpipe/orientation/representation_lerp.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::angleBetween;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;
using std::numbers::pi;

TEST(SlerpContract, EndpointsExactUnitLengthEqualStepsShortArc) {
    RandomRotations random;
    for (int i = 0; i < 200; ++i) {
        Quaterniond a = random.quaternion(), b = random.quaternion();
        if (dot(a, b) < 0) b = -b;  // so that the endpoint b itself is the expected value
        Quaterniond at0 = slerp(a, b, 0.0), at1 = slerp(a, b, 1.0);
        // Endpoints exactly, bit for bit (the normalized inputs).
        EXPECT_EQ(at0, unit(a));
        EXPECT_EQ(at1, unit(b));
        // Ten equal steps in t: ten equal angles, each a tenth of the whole arc.
        double total = angleBetween(a, b);
        Quaterniond previous = a;
        for (int k = 1; k <= 10; ++k) {
            Quaterniond q = slerp(a, b, k / 10.0);
            // Unit length to rounding: the normalization q / ‖q‖ rounds each component and the
            // square root, a few ulps of 1 (2.2e-16 each).
            EXPECT_NEAR(length(q), 1.0, 1e-15);
            EXPECT_NEAR(angleBetween(previous, q), total / 10, 1e-12);
            previous = q;
        }
        // Shortest arc: towards −b the path is the same (as rotations) and never longer than π.
        EXPECT_LT(angleBetween(slerp(a, -b, 0.5), slerp(a, b, 0.5)), 1e-12);
        EXPECT_LE(total, pi + 1e-12);
    }
}

TEST(SlerpContract, StableForNearlyEqualKeys) {
    // Keys 1e-10 rad apart: the arc is below the linear threshold only for 1e-9, so this
    // exercises the sin(Ω) branch with Ω ≈ 1e-10; the halfway rotation must be 5e-11 from a.
    Quaterniond a = quaternionFromAxisAngle(Vec3d{0, 0, 1}, 0.3);
    Quaterniond b = quaternionFromAxisAngle(Vec3d{0, 0, 1}, 0.3 + 1e-10);
    Quaterniond h = slerp(a, b, 0.5);
    EXPECT_NEAR(quaternionToAxisAngle(h).angle, 0.3 + 5e-11, 1e-15);
    // Identical keys: no 0/0.
    Quaterniond same = slerp(a, a, 0.37);
    EXPECT_LT(length(same - a), 1e-16);
}

TEST(Nlerp, SameGreatCircleAsSlerpButNotConstantSpeed) {
    Quaterniond a, b = quaternionFromAxisAngle(Vec3d{1, 0, 0}, 2.0);
    // nlerp stays on the arc (rotation about x), but at t = 1/4 it is ahead of slerp's 0.5 rad:
    // tan-weighted: angle = 2 atan2(t sin(Ω), (1 − t) + t cos(Ω)) with Ω = 1 (half of 2 rad).
    Quaterniond q = nlerp(a, b, 0.25);
    AxisAngled aa = quaternionToAxisAngle(q);
    EXPECT_LT(maxDifference(aa.axis, Vec3d{1, 0, 0}), 1e-15);
    double expected = 2 * std::atan2(0.25 * std::sin(1.0), 0.75 + 0.25 * std::cos(1.0));
    EXPECT_NEAR(aa.angle, expected, 1e-14);
    EXPECT_LT(expected, 0.5);  // behind slerp near the start (faster in the middle)
    // Shortest arc: −b gives the same path.
    EXPECT_LT(angleBetween(nlerp(a, -b, 0.25), q), 1e-15);
}

TEST(RepresentationLerp, AboutOneAxisEveryMethodIsSlerp) {
    // About a single axis every parameterization is linear in the angle: all agree.
    Vec3d axis = normalize(Vec3d{1, 2, 3});
    Quaterniond a = quaternionFromAxisAngle(axis, 0.2), b = quaternionFromAxisAngle(axis, 1.4);
    for (double t : {0.1, 0.5, 0.8}) {
        Quaterniond reference = slerp(a, b, t);
        Quaterniond viaAxisAngle = axisAngleToQuaternion(lerpAxisAngle(AxisAngled{0.2, axis}, AxisAngled{1.4, axis}, t));
        Quaterniond viaExpmap = expmapToQuaternion(lerpExpmap(axis * 0.2, axis * 1.4, t));
        EXPECT_LT(angleBetween(reference, viaAxisAngle), 1e-14);
        EXPECT_LT(angleBetween(reference, viaExpmap), 1e-14);
        EXPECT_NEAR(angleBetween(a, reference), t * 1.2, 1e-14);
    }
}

TEST(RepresentationLerp, GimbalLockPathsDifferFromSlerp) {
    // The notes' example: from fixed-xyz (0, 90, 0) to (90, 0, 90). Both ends are the same
    // rotations in every method; the paths between are not.
    AxisOrder xyz{0, 1, 2};
    FixedAnglesd from{xyz, {0, pi / 2, 0}}, to{xyz, {pi / 2, 0, pi / 2}};
    Quaterniond a = fixedAnglesToQuaternion(from), b = fixedAnglesToQuaternion(to);
    EulerAnglesd eFrom = fixedToEulerAngles(from), eTo = fixedToEulerAngles(to);
    double fixedWorst = 0, eulerWorst = 0, expmapWorst = 0;
    for (int k = 1; k < 10; ++k) {
        double t = k / 10.0;
        Quaterniond s = slerp(a, b, t);
        fixedWorst = std::max(fixedWorst, angleBetween(s, fixedAnglesToQuaternion(lerpFixedAngles(from, to, t))));
        eulerWorst = std::max(eulerWorst, angleBetween(s, eulerAnglesToQuaternion(lerpEulerAngles(eFrom, eTo, t))));
        Vec3d r = lerpExpmap(quaternionToExpmap(a), quaternionToExpmap(b), t);
        expmapWorst = std::max(expmapWorst, angleBetween(s, expmapToQuaternion(r)));
    }
    // Fixed angles xyz = Euler angles zyx reversed: the same triple path, the same rotations.
    EXPECT_NEAR(fixedWorst, eulerWorst, 1e-12);
    EXPECT_GT(degrees(fixedWorst), 10.0);
    // The expmap path is much closer to the great arc (it is exact about one axis) but not on it.
    EXPECT_GT(degrees(expmapWorst), 0.01);
    EXPECT_LT(expmapWorst, fixedWorst);
    // The ends agree for every method.
    EXPECT_LT(angleBetween(fixedAnglesToQuaternion(lerpFixedAngles(from, to, 1.0)), b), 1e-15);
}

TEST(RepresentationLerp, AxisAngleWithDifferentAxesLeavesTheGreatArc) {
    AxisAngled a{1.0, {1, 0, 0}}, b{1.0, {0, 1, 0}};
    Quaterniond qa = axisAngleToQuaternion(a), qb = axisAngleToQuaternion(b);
    // Halfway: the axis is (1, 1, 0)/√2 and the angle 1 — slerp's midpoint has a smaller angle.
    AxisAngled mid = lerpAxisAngle(a, b, 0.5);
    EXPECT_LT(maxDifference(mid.axis, normalize(Vec3d{1, 1, 0})), 1e-15);
    EXPECT_DOUBLE_EQ(mid.angle, 1.0);
    EXPECT_GT(angleBetween(axisAngleToQuaternion(mid), slerp(qa, qb, 0.5)), 0.01);
}
