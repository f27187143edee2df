// Every pair of representations, both ways: each A → B → A returns the same rotation, for
// random rotations and at 0, tiny angles and 180°; the stable formulas beat the naive ones
// where the notes' formulas lose digits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/conversions.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMatrixTolerance = 1e-12;  // the round-trip requirement (double)

// Rotations to test: random ones, plus the hard cases for this axis.
std::vector<Mat3d> testRotations(RandomRotations& random, int count) {
    std::vector<Mat3d> rotations = {Mat3d::identity()};
    for (int i = 0; i < count; ++i) {
        rotations.push_back(quaternionToMatrix(random.quaternion()));
        Vec3d axis = random.unitVector();
        rotations.push_back(rotationAxisAngle3(axis, kPi));
        rotations.push_back(rotationAxisAngle3(axis, kPi - 1e-9));
        rotations.push_back(rotationAxisAngle3(axis, 1e-9));
        rotations.push_back(rotationAxisAngle3(axis, 1e-300));
    }
    return rotations;
}

}  // namespace

TEST(Conversions, EveryPairBothWays) {
    RandomRotations random;
    const AxisOrder xyz{0, 1, 2}, zxz{2, 0, 2}, yzx{1, 2, 0};
    for (const Mat3d& m : testRotations(random, 400)) {
        const Quaterniond q = matrixToQuaternion(m);
        const AxisAngled aa = matrixToAxisAngle(m);
        const Vec3d r = matrixToExpmap(m);
        const FixedAnglesd f = matrixToFixedAngles(m, xyz);
        const EulerAnglesd e = matrixToEulerAngles(m, zxz);
        auto same = [&](const Mat3d& other, const char* path) {
            EXPECT_LT(maxDifference(other, m), kMatrixTolerance) << path;
        };
        // matrix ↔ each
        same(quaternionToMatrix(q), "matrix→quat→matrix");
        same(axisAngleToMatrix(aa), "matrix→axis-angle→matrix");
        same(expmapToMatrix(r), "matrix→expmap→matrix");
        same(fixedAnglesToMatrix(f), "matrix→fixed→matrix");
        same(eulerAnglesToMatrix(e), "matrix→euler→matrix");
        // quaternion ↔ axis-angle, expmap, fixed, Euler
        same(quaternionToMatrix(axisAngleToQuaternion(quaternionToAxisAngle(q))), "quat→aa→quat");
        same(axisAngleToMatrix(quaternionToAxisAngle(axisAngleToQuaternion(aa))), "aa→quat→aa");
        same(quaternionToMatrix(expmapToQuaternion(quaternionToExpmap(q))), "quat→expmap→quat");
        same(expmapToMatrix(quaternionToExpmap(expmapToQuaternion(r))), "expmap→quat→expmap");
        same(quaternionToMatrix(fixedAnglesToQuaternion(quaternionToFixedAngles(q, yzx))), "quat→fixed→quat");
        same(fixedAnglesToMatrix(quaternionToFixedAngles(fixedAnglesToQuaternion(f), xyz)), "fixed→quat→fixed");
        same(quaternionToMatrix(eulerAnglesToQuaternion(quaternionToEulerAngles(q, yzx))), "quat→euler→quat");
        same(eulerAnglesToMatrix(quaternionToEulerAngles(eulerAnglesToQuaternion(e), zxz)), "euler→quat→euler");
        // axis-angle ↔ expmap, fixed, Euler
        same(axisAngleToMatrix(expmapToAxisAngle(axisAngleToExpmap(aa))), "aa→expmap→aa");
        same(expmapToMatrix(axisAngleToExpmap(expmapToAxisAngle(r))), "expmap→aa→expmap");
        same(axisAngleToMatrix(fixedAnglesToAxisAngle(axisAngleToFixedAngles(aa, zxz))), "aa→fixed→aa");
        same(fixedAnglesToMatrix(axisAngleToFixedAngles(fixedAnglesToAxisAngle(f), xyz)), "fixed→aa→fixed");
        same(axisAngleToMatrix(eulerAnglesToAxisAngle(axisAngleToEulerAngles(aa, xyz))), "aa→euler→aa");
        same(eulerAnglesToMatrix(axisAngleToEulerAngles(eulerAnglesToAxisAngle(e), zxz)), "euler→aa→euler");
        // expmap ↔ fixed, Euler
        same(expmapToMatrix(fixedAnglesToExpmap(expmapToFixedAngles(r, yzx))), "expmap→fixed→expmap");
        same(fixedAnglesToMatrix(expmapToFixedAngles(fixedAnglesToExpmap(f), xyz)), "fixed→expmap→fixed");
        same(expmapToMatrix(eulerAnglesToExpmap(expmapToEulerAngles(r, xyz))), "expmap→euler→expmap");
        same(eulerAnglesToMatrix(expmapToEulerAngles(eulerAnglesToExpmap(e), zxz)), "euler→expmap→euler");
        // fixed ↔ Euler in another order
        same(fixedAnglesToMatrix(eulerToFixedAngles(fixedToEulerAngles(f, yzx), xyz)), "fixed→euler→fixed");
        same(eulerAnglesToMatrix(fixedToEulerAngles(eulerToFixedAngles(e, yzx), zxz)), "euler→fixed→euler");
    }
}

TEST(Conversions, AxisAngleCanonicalForm) {
    RandomRotations random;
    for (int i = 0; i < 1000; ++i) {
        AxisAngled aa = matrixToAxisAngle(quaternionToMatrix(random.quaternion()));
        EXPECT_GE(aa.angle, 0.0);
        EXPECT_LE(aa.angle, kPi);
        EXPECT_NEAR(length(aa.axis), 1.0, 1e-15);
    }
    // A hand case: 90° about −z comes back as 90° about −z (not 270° about z).
    AxisAngled aa = matrixToAxisAngle(rotationZ3(-kPi / 2));
    EXPECT_NEAR(aa.angle, kPi / 2, 1e-15);
    EXPECT_LT(maxDifference(aa.axis, Vec3d{0, 0, -1}), 1e-15);
    // 180° about −y: the axis's first non-zero component is made positive.
    aa = matrixToAxisAngle(Mat3d::fromRows({-1, 0, 0}, {0, 1, 0}, {0, 0, -1}));
    EXPECT_EQ(aa.angle, kPi);
    EXPECT_EQ(aa.axis, Vec3d(0, 1, 0));
    // The identity has the documented axis.
    aa = matrixToAxisAngle(Mat3d::identity());
    EXPECT_EQ(aa.angle, 0.0);
    EXPECT_EQ(aa.axis, Vec3d(1, 0, 0));
}

TEST(Conversions, TinyAnglesKeepTheirDigits) {
    // θ = 2 atan2(‖v‖, s) keeps a 1e-9 rad angle to full precision; the slide's 2 acos(s)
    // returns 0, because s = cos(5e-10) rounds to exactly 1.
    for (double angle : {1e-9, 3e-12, 1e-200}) {
        Quaterniond q = quaternionFromAxisAngle(Vec3d{0, 0.6, 0.8}, angle);
        EXPECT_NEAR(quaternionToAxisAngle(q).angle, angle, angle * 1e-15);
        EXPECT_NEAR(matrixToAxisAngle(rotationAxisAngle3(Vec3d{0, 0.6, 0.8}, angle)).angle, angle, angle * 1e-6);
        EXPECT_NEAR(vectorLength(quaternionToExpmap(q)), angle, angle * 1e-15);
    }
    EXPECT_EQ(2 * std::acos(quaternionFromAxisAngle(Vec3d{0, 0, 1}, 1e-9).s), 0.0);
}

TEST(Conversions, ExponentialMapNearZeroAndPi) {
    RandomRotations random;
    for (int i = 0; i < 1000; ++i) {
        Vec3d axis = random.unitVector();
        for (double theta : {0.0, 1e-300, 1e-12, 1e-6, 1e-3 * (1 - 1e-12), 1e-3, 0.5, kPi - 1e-7, kPi - 1e-12}) {
            Vec3d r = axis * theta;
            Quaterniond q = expmapToQuaternion(r);
            // Independent: [cos θ/2, sin θ/2 Â] straight from the definition, in long double,
            // for the vector r actually passed (axis · θ has rounded θ by an ulp or two).
            long double exactTheta = std::sqrt(static_cast<long double>(r.x) * r.x +
                                               static_cast<long double>(r.y) * r.y + static_cast<long double>(r.z) * r.z);
            long double halfSinc = exactTheta > 0 ? std::sin(exactTheta / 2) / exactTheta : 0.5L;
            // θ = ‖r‖ is computed in double with up to 2 ulps of error (3-argument hypot), and
            // s = cos(θ/2) moves by half of that: ulp(θ); plus two roundings of s itself (cos,
            // normalization), at most ε for s ≤ 1.
            double ulpOfTheta = std::nextafter(theta, 4.0) - theta;
            EXPECT_NEAR(q.s, static_cast<double>(std::cos(exactTheta / 2)),
                        ulpOfTheta + std::numeric_limits<double>::epsilon());
            EXPECT_LT(maxDifference(q.v, Vec3d(static_cast<double>(r.x * halfSinc), static_cast<double>(r.y * halfSinc),
                                               static_cast<double>(r.z * halfSinc))),
                      2.5e-16);
            // log ∘ exp = identity, relative to θ (no blow-up at 0, none at π).
            EXPECT_LT(maxDifference(quaternionToExpmap(q), r), 4e-16 * std::max(theta, 1e-300) + 1e-300) << theta;
            EXPECT_LT(maxDifference(expmapToMatrix(r), rotationAxisAngle3(axis, theta)), 2e-15);
        }
        // Exactly π: the norm stays π and both signs of the axis give the same rotation. The
        // norm is π only to a few ulps (4.4e-16 each), and r and −r are rotations by θ and
        // 2π − θ about the same line, so they differ by up to 2|θ − π| ≈ 4e-15.
        Vec3d r = quaternionToExpmap(quaternionFromAxisAngle(axis, kPi));
        EXPECT_NEAR(length(r), kPi, 1e-15);
        EXPECT_LE(vectorLength(r), kPi);  // the contract: never above π, not even by an ulp
        EXPECT_LE(vectorLength(quaternionToExpmap(Quaterniond{0, axis})), kPi);
        EXPECT_LT(maxDifference(expmapToMatrix(r), expmapToMatrix(-r)), 4e-15);
        // Beyond π the log comes back on the short side: norm ≤ π.
        Vec3d longWay = axis * (1.5 * kPi);
        EXPECT_LE(length(quaternionToExpmap(expmapToQuaternion(longWay))), kPi);
        EXPECT_LT(maxDifference(expmapToMatrix(quaternionToExpmap(expmapToQuaternion(longWay))), expmapToMatrix(longWay)),
                  1e-14);
    }
}

TEST(Conversions, RotationMatrixInTransformationMatrixAndFromUnitCoordinateSystem) {
    Mat3d rotation = quaternionToMatrix(unit(Quaterniond{0.9, 0.1, -0.3, 0.2}));
    Mat4d tm = rotationToTransformationMatrix(rotation);
    EXPECT_EQ(rotationOfTransformationMatrix(tm), rotation);
    EXPECT_TRUE(tm.isAffine());
    EXPECT_EQ(tm.translation(), Vec3d(0, 0, 0));
    // The notes' TUCS: the RM's columns are the images of the unit axes.
    Vec3d x = rotation * Vec3d{1, 0, 0}, y = rotation * Vec3d{0, 1, 0}, z = rotation * Vec3d{0, 0, 1};
    EXPECT_EQ(rotationFromTransformedUnitCoordinateSystem(x, y, z), rotation);
    // By hand: x ↦ y, y ↦ z, z ↦ x is the 120° turn about (1 1 1).
    Mat3d cycle = rotationFromTransformedUnitCoordinateSystem(Vec3d{0, 1, 0}, Vec3d{0, 0, 1}, Vec3d{1, 0, 0});
    AxisAngled aa = matrixToAxisAngle(cycle);
    EXPECT_NEAR(aa.angle, 2 * kPi / 3, 1e-15);
    EXPECT_LT(maxDifference(aa.axis, normalize(Vec3d{1, 1, 1})), 1e-15);
    EXPECT_TRUE(isRotationMatrix(cycle, 1e-15));
    EXPECT_FALSE(isRotationMatrix(Mat3d::fromRows({1, 0, 0}, {0, 1, 0}, {0, 0, -1}), 1e-6));
}

TEST(Conversions, FloatInstantiation) {
    // Float tolerance for matrix elements: 32 ulps of 1 (3.8e-6), as in test_angles.cpp: a
    // conversion and its inverse are each a few dozen roundings of numbers ≤ 1.
    constexpr float kFloatTolerance = 32 * std::numeric_limits<float>::epsilon();
    RandomRotations random;
    for (int i = 0; i < 1000; ++i) {
        Mat3f m(quaternionToMatrix(random.quaternion()));
        EXPECT_LT(maxDifference(quaternionToMatrix(matrixToQuaternion(m)), m), kFloatTolerance);
        EXPECT_LT(maxDifference(axisAngleToMatrix(matrixToAxisAngle(m)), m), kFloatTolerance);
        EXPECT_LT(maxDifference(expmapToMatrix(matrixToExpmap(m)), m), kFloatTolerance);
        EXPECT_LT(maxDifference(fixedAnglesToMatrix(matrixToFixedAngles(m, AxisOrder{2, 1, 0})), m), kFloatTolerance);
        EXPECT_LT(maxDifference(eulerAnglesToMatrix(matrixToEulerAngles(m, AxisOrder{1, 0, 1})), m), kFloatTolerance);
        // 180° and tiny angles in float.
        Vec3f axis(random.unitVector());
        for (float angle : {std::numbers::pi_v<float>, 1e-6f, 1e-30f}) {
            Mat3f r = axisAngleToMatrix(AxisAnglef{angle, axis});
            EXPECT_LT(maxDifference(expmapToMatrix(matrixToExpmap(r)), r), kFloatTolerance) << angle;
            EXPECT_LT(maxDifference(quaternionToMatrix(matrixToQuaternion(r)), r), kFloatTolerance) << angle;
        }
    }
}
