// Fixed and Euler angles in all twelve orders: definitions against hand-computed rotations,
// the fixed = reversed-Euler identity, extraction round trips (random, at and within 1e-7°
// of gimbal lock, at 180°, tiny), canonical ranges, and the float instantiation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/euler_angles.hpp>
#include <rasterpipe/orientation/fixed_angles.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTight = 2e-15;             // a few roundings of numbers ≤ 1
constexpr double kMatrixTolerance = 1e-12;   // the round-trip requirement (double)
constexpr double kNearLockRadians = 1e-7 * kPi / 180;  // 1e-7°

// Canonical ranges: middle in [−π/2, π/2] or [0, π], outer angles in (−π, π].
void expectCanonical(const Vec3d& angles, AxisOrder order) {
    EXPECT_TRUE(std::isfinite(angles.x) && std::isfinite(angles.y) && std::isfinite(angles.z));
    EXPECT_GT(angles.x, -kPi);
    EXPECT_LE(angles.x, kPi);
    EXPECT_GT(angles.z, -kPi);
    EXPECT_LE(angles.z, kPi);
    if (order.repeatsAxis()) {
        EXPECT_GE(angles.y, 0.0);
        EXPECT_LE(angles.y, kPi);
    } else {
        EXPECT_GE(angles.y, -kPi / 2);
        EXPECT_LE(angles.y, kPi / 2);
    }
}

// Matrix → angles → matrix for both kinds, plus the canonical-range check.
void expectRoundTrip(const Mat3d& m, AxisOrder order, double tolerance = kMatrixTolerance) {
    EulerAnglesd e = matrixToEulerAngles(m, order);
    FixedAnglesd f = matrixToFixedAngles(m, order);
    expectCanonical(e.angles, order);
    expectCanonical(f.angles, order);
    EXPECT_LT(maxDifference(eulerAnglesToMatrix(e), m), tolerance) << axisOrderName(order);
    EXPECT_LT(maxDifference(fixedAnglesToMatrix(f), m), tolerance) << axisOrderName(order);
}

// The middle angle values at which `order` locks.
std::vector<double> lockAngles(AxisOrder order) {
    return order.repeatsAxis() ? std::vector<double>{0.0, kPi} : std::vector<double>{-kPi / 2, kPi / 2};
}

}  // namespace

TEST(Angles, FixedXyzIsTheNotesProductAndRotatesKnownVectors) {
    // fixed-xyz (α, β, γ): P' = Rz(γ) Ry(β) Rx(α) P, the notes' matrices from transforms.hpp.
    double a = 0.3, b = -0.7, c = 1.9;
    Mat3d expected = rotationZ3(c) * rotationY3(b) * rotationX3(a);
    EXPECT_LT(maxDifference(fixedAnglesToMatrix(FixedAnglesd{{0, 1, 2}, {a, b, c}}), expected), kTight);
    // By hand: fixed-xyz (90, 90, 0) first turns y about the global x to z, then z about the
    // global y to x. So y ↦ x; and x (untouched by Rx) ↦ −z.
    Mat3d m = fixedAnglesDegreesToMatrix(AxisOrder{0, 1, 2}, Vec3d{90, 90, 0});
    EXPECT_EQ(m * Vec3d(0, 1, 0), Vec3d(1, 0, 0));
    EXPECT_EQ(m * Vec3d(1, 0, 0), Vec3d(0, 0, -1));
    // Euler-xyz (90, 90, 0) = Rx(90) Ry(90): y is untouched by Ry, then Rx takes it to z.
    Mat3d e = eulerAnglesDegreesToMatrix(AxisOrder{0, 1, 2}, Vec3d{90, 90, 0});
    EXPECT_EQ(e * Vec3d(0, 1, 0), Vec3d(0, 0, 1));
    EXPECT_LT(maxDifference(eulerAnglesToMatrix(EulerAnglesd{{0, 1, 2}, {a, b, c}}),
                            rotationX3(a) * rotationY3(b) * rotationZ3(c)),
              kTight);
    // zxz (φ, θ, ψ) Euler = Rz(φ) Rx(θ) Rz(ψ), the classical mechanics convention.
    EXPECT_LT(maxDifference(eulerAnglesToMatrix(EulerAnglesd{{2, 0, 2}, {a, b, c}}),
                            rotationZ3(a) * rotationX3(b) * rotationZ3(c)),
              kTight);
}

TEST(Angles, DegreeTrigIsExactAtQuarterTurns) {
    for (double d = -1080; d <= 1080; d += 90) {
        CosSin<double> cs = cosSinDegrees(d);
        int quarter = ((static_cast<int>(d) / 90) % 4 + 4) % 4;
        EXPECT_EQ(cs.cos, (quarter == 0 ? 1.0 : quarter == 2 ? -1.0 : 0.0)) << d;
        EXPECT_EQ(cs.sin, (quarter == 1 ? 1.0 : quarter == 3 ? -1.0 : 0.0)) << d;
        EXPECT_FALSE(std::signbit(cs.cos) && cs.cos == 0) << d;
    }
    EXPECT_EQ(cosSinDegrees(45.0).cos, cosSinDegrees(45.0).sin);
    EXPECT_EQ(cosSinDegrees(-135.0).cos, cosSinDegrees(-135.0).sin);
    EXPECT_EQ(cosSinDegrees(135.0).cos, -cosSinDegrees(135.0).sin);
    // Elsewhere: within two ulps (ε for |x| ≤ 1) of cos and sin evaluated in long double.
    // (cos(radians(d)) in double is worse for large d: radians(d) rounds in proportion to d.)
    for (double d = -400; d < 400; d += 7.3) {
        long double x = static_cast<long double>(d) * (std::numbers::pi_v<long double> / 180);
        EXPECT_NEAR(cosSinDegrees(d).cos, static_cast<double>(std::cos(x)), std::numeric_limits<double>::epsilon()) << d;
        EXPECT_NEAR(cosSinDegrees(d).sin, static_cast<double>(std::sin(x)), std::numeric_limits<double>::epsilon()) << d;
    }
}

TEST(Angles, DegreePathIsExactAtQuarterTurnsAndAgreesWithRadians) {
    Mat3d m = fixedAnglesDegreesToMatrix(AxisOrder{0, 1, 2}, Vec3d{0, 90, 0});
    EXPECT_EQ(m, Mat3d::fromRows({0, 0, 1}, {0, 1, 0}, {-1, 0, 0}));
    RandomRotations random;
    for (AxisOrder order : kAllAxisOrders)
        for (int i = 0; i < 100; ++i) {
            Vec3d d{random.uniform(-720, 720), random.uniform(-720, 720), random.uniform(-720, 720)};
            Vec3d r{radians(d.x), radians(d.y), radians(d.z)};
            EXPECT_LT(maxDifference(fixedAnglesDegreesToMatrix(order, d), fixedAnglesToMatrix(FixedAnglesd{order, r})),
                      1e-13);
            EXPECT_LT(maxDifference(eulerAnglesDegreesToMatrix(order, d), eulerAnglesToMatrix(EulerAnglesd{order, r})),
                      1e-13);
        }
}

TEST(Angles, FixedEqualsEulerInReverseOrderForAllOrders) {
    RandomRotations random;
    for (AxisOrder order : kAllAxisOrders) {
        for (int i = 0; i < 200; ++i) {
            Vec3d angles{random.uniform(-kPi, kPi), random.uniform(-kPi, kPi), random.uniform(-kPi, kPi)};
            Mat3d fixed = fixedAnglesToMatrix(FixedAnglesd{order, angles});
            Mat3d euler = eulerAnglesToMatrix(EulerAnglesd{order.reversed(), {angles.z, angles.y, angles.x}});
            EXPECT_LT(maxDifference(fixed, euler), kTight) << axisOrderName(order);
            // And vice versa: Euler-ORDER = fixed-reverse(ORDER) reversed.
            Mat3d euler2 = eulerAnglesToMatrix(EulerAnglesd{order, angles});
            Mat3d fixed2 = fixedAnglesToMatrix(FixedAnglesd{order.reversed(), {angles.z, angles.y, angles.x}});
            EXPECT_LT(maxDifference(euler2, fixed2), kTight) << axisOrderName(order);
            // Extraction keeps the identity exactly.
            Mat3d m = quaternionToMatrix(random.quaternion());
            FixedAnglesd f = matrixToFixedAngles(m, order);
            EulerAnglesd e = matrixToEulerAngles(m, order.reversed());
            EXPECT_EQ(f.angles, Vec3d(e.angles.z, e.angles.y, e.angles.x));
        }
    }
}

TEST(Angles, RandomRotationsRoundTripInEveryOrder) {
    RandomRotations random;
    for (AxisOrder order : kAllAxisOrders)
        for (int i = 0; i < 1000; ++i) expectRoundTrip(quaternionToMatrix(random.quaternion()), order);
}

TEST(Angles, CanonicalAnglesComeBackUnchangedAwayFromLock) {
    RandomRotations random;
    for (AxisOrder order : kAllAxisOrders)
        for (int i = 0; i < 300; ++i) {
            // Middle angle at least 1° from lock; there the angles are well conditioned
            // (error ≤ rounding / sin 1° ≈ 60 × rounding).
            double low = order.repeatsAxis() ? radians(1.0) : -radians(89.0);
            double high = order.repeatsAxis() ? radians(179.0) : radians(89.0);
            Vec3d angles{random.uniform(-kPi, kPi), random.uniform(low, high), random.uniform(-kPi, kPi)};
            EulerAnglesd e = matrixToEulerAngles(eulerAnglesToMatrix(EulerAnglesd{order, angles}), order);
            EXPECT_LT(maxDifference(e.angles, angles), 1e-12) << axisOrderName(order);
            FixedAnglesd f = matrixToFixedAngles(fixedAnglesToMatrix(FixedAnglesd{order, angles}), order);
            EXPECT_LT(maxDifference(f.angles, angles), 1e-12) << axisOrderName(order);
        }
}

TEST(Angles, AtAndNearGimbalLockNoNaNAndExactRoundTrip) {
    RandomRotations random;
    for (AxisOrder order : kAllAxisOrders)
        for (double lock : lockAngles(order))
            for (double offset : {0.0, kNearLockRadians, -kNearLockRadians, 1e-9 * kNearLockRadians, 1e-4}) {
                for (int i = 0; i < 100; ++i) {
                    Vec3d angles{random.uniform(-kPi, kPi), lock + offset, random.uniform(-kPi, kPi)};
                    expectRoundTrip(eulerAnglesToMatrix(EulerAnglesd{order, angles}), order);
                    expectRoundTrip(fixedAnglesToMatrix(FixedAnglesd{order, angles}), order);
                }
            }
}

TEST(Angles, GimbalLockRuleFirstEulerAngleIsZero) {
    // Exactly at lock (degree path: exact 90° / 0° / 180°) the documented rule applies: the
    // first Euler angle — the last fixed angle — is 0 and the other outer angle carries the
    // rotation.
    for (AxisOrder order : kAllAxisOrders) {
        for (double lockDegrees : order.repeatsAxis() ? std::vector<double>{0, 180} : std::vector<double>{-90, 90}) {
            Mat3d m = eulerAnglesDegreesToMatrix(order, Vec3d{25, lockDegrees, 40});
            EulerAnglesd e = matrixToEulerAngles(m, order);
            EXPECT_EQ(e.angles.x, 0.0) << axisOrderName(order) << " " << lockDegrees;
            EXPECT_NEAR(degrees(e.angles.y), lockDegrees, 1e-12);
            EXPECT_LT(maxDifference(eulerAnglesToMatrix(e), m), kTight);
            FixedAnglesd f = matrixToFixedAngles(fixedAnglesDegreesToMatrix(order, Vec3d{25, lockDegrees, 40}), order);
            EXPECT_EQ(f.angles.z, 0.0) << axisOrderName(order);
        }
    }
    // The notes' example: fixed-xyz (0, 90, 0) extracts as itself.
    FixedAnglesd f = matrixToFixedAngles(fixedAnglesDegreesToMatrix(AxisOrder{0, 1, 2}, Vec3d{0, 90, 0}), {0, 1, 2});
    EXPECT_EQ(f.angles, Vec3d(0, kPi / 2, 0));
}

TEST(Angles, HalfTurnsAndTinyRotations) {
    RandomRotations random;
    for (AxisOrder order : kAllAxisOrders)
        for (int i = 0; i < 200; ++i) {
            Vec3d axis = random.unitVector();
            expectRoundTrip(rotationAxisAngle3(axis, kPi), order);
            expectRoundTrip(rotationAxisAngle3(axis, random.uniform(-1e-9, 1e-9)), order);
            expectRoundTrip(rotationAxisAngle3(axis, kPi - 1e-9), order);
        }
    // Half turns about coordinate axes and the identity.
    for (AxisOrder order : kAllAxisOrders) {
        expectRoundTrip(Mat3d::identity(), order);
        expectRoundTrip(Mat3d::fromRows({1, 0, 0}, {0, -1, 0}, {0, 0, -1}), order);
        expectRoundTrip(Mat3d::fromRows({-1, 0, 0}, {0, 1, 0}, {0, 0, -1}), order);
        expectRoundTrip(Mat3d::fromRows({-1, 0, 0}, {0, -1, 0}, {0, 0, 1}), order);
    }
}

TEST(Angles, FloatInstantiation) {
    // Float tolerance for matrix elements: 32 ulps of 1 (3.8e-6). Building the matrix (three
    // elementary rotations, two 3×3 products), extracting (hypot, atan2, one more rotation)
    // and rebuilding each round a few times by half an ulp.
    constexpr float kFloatTolerance = 32 * std::numeric_limits<float>::epsilon();
    RandomRotations random;
    auto floatDifference = [](const Mat3f& a, const Mat3f& b) { return maxDifference(a, b); };
    for (AxisOrder order : kAllAxisOrders)
        for (int i = 0; i < 300; ++i) {
            Mat3f m(quaternionToMatrix(random.quaternion()));
            EXPECT_LT(floatDifference(eulerAnglesToMatrix(matrixToEulerAngles(m, order)), m), kFloatTolerance);
            EXPECT_LT(floatDifference(fixedAnglesToMatrix(matrixToFixedAngles(m, order)), m), kFloatTolerance);
            // At lock (exactly, by the degree path).
            float lock = order.repeatsAxis() ? 180.0f : 90.0f;
            Mat3f locked = eulerAnglesDegreesToMatrix(order, Vec3f{float(random.uniform(-180, 180)), lock,
                                                                    float(random.uniform(-180, 180))});
            EulerAnglesf e = matrixToEulerAngles(locked, order);
            EXPECT_TRUE(std::isfinite(e.angles.x) && std::isfinite(e.angles.z));
            EXPECT_LT(floatDifference(eulerAnglesToMatrix(e), locked), kFloatTolerance);
        }
}
