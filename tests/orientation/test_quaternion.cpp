// Quaternions against hand-computed products and rotations, the notes' identities, and the
// notes' (wrong) matrix slide against the axis-angle matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/axis_angle.hpp>
#include <rasterpipe/orientation/quaternion.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;

namespace {

constexpr double kPi = std::numbers::pi;
// Double tolerances: a handful of roundings of numbers of magnitude ≤ 1 (≈ 10 ulps).
constexpr double kTight = 2e-15;
// Matrix-level agreement required by the issue for every round trip in double.
constexpr double kMatrixTolerance = 1e-12;

// The slide "Unit Quaternion Conversions", transcribed exactly as printed.
Mat3d notesSlideMatrix(const Quaterniond& q) {
    double s = q.s, x = q.v.x, y = q.v.y, z = q.v.z;
    return Mat3d::fromRows({1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * s * z, 2 * x * z - 2 * s * y},
                           {2 * x * y - 2 * s * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * s * x},
                           {2 * x * z - 2 * s * y, 2 * y * z - 2 * s * x, 1 - 2 * x * x - 2 * y * y});
}

void expectQuaternionNear(const Quaterniond& a, const Quaterniond& b, double tolerance) {
    EXPECT_NEAR(a.s, b.s, tolerance);
    EXPECT_NEAR(a.v.x, b.v.x, tolerance);
    EXPECT_NEAR(a.v.y, b.v.y, tolerance);
    EXPECT_NEAR(a.v.z, b.v.z, tolerance);
}

}  // namespace

TEST(Quaternion, ArithmeticByHand) {
    Quaterniond p{1, 2, 3, 4}, q{5, 6, 7, 8};
    // Hamilton product worked by hand: s = 5 − (12 + 21 + 32) = −60;
    // v = 5(2,3,4) + 1(6,7,8) + (2,3,4) × (6,7,8) = (16,22,28) + (−4,8,−4) = (12,30,24).
    EXPECT_EQ(p * q, (Quaterniond{-60, 12, 30, 24}));
    EXPECT_EQ(q * p, (Quaterniond{-60, 20, 14, 32}));  // cross product changes sign
    EXPECT_EQ(p + q, (Quaterniond{6, 8, 10, 12}));
    EXPECT_EQ(dot(p, q), 70.0);
    EXPECT_DOUBLE_EQ(length(p), std::sqrt(30.0));
    EXPECT_EQ(Quaterniond::fromVector({1, 2, 3}), (Quaterniond{0, 1, 2, 3}));
    expectQuaternionNear(inverse(p), Quaterniond{1, -2, -3, -4} / 30.0, kTight);
    expectQuaternionNear(p * inverse(p), Quaterniond::identity(), kTight);
    expectQuaternionNear(inverse(p) * p, Quaterniond::identity(), kTight);
    EXPECT_NEAR(length(unit(p)), 1.0, kTight);
}

TEST(Quaternion, RotatesKnownVectorsByHand) {
    // 90° about z: [cos 45°, (0 0 sin 45°)] takes x to y and y to −x.
    Quaterniond z90 = quaternionFromAxisAngle(Vec3d{0, 0, 1}, kPi / 2);
    EXPECT_LT(maxDifference(rotate(z90, Vec3d{1, 0, 0}), Vec3d{0, 1, 0}), kTight);
    EXPECT_LT(maxDifference(rotate(z90, Vec3d{0, 1, 0}), Vec3d{-1, 0, 0}), kTight);
    // 120° about (1 1 1)/√3 cycles the axes: x → y → z → x. q = [1/2, (1/2 1/2 1/2)].
    Quaterniond cycle{0.5, 0.5, 0.5, 0.5};
    EXPECT_LT(maxDifference(rotate(cycle, Vec3d{1, 0, 0}), Vec3d{0, 1, 0}), kTight);
    EXPECT_LT(maxDifference(rotate(cycle, Vec3d{0, 1, 0}), Vec3d{0, 0, 1}), kTight);
    EXPECT_LT(maxDifference(quaternionToMatrix(cycle), Mat3d::fromRows({0, 0, 1}, {1, 0, 0}, {0, 1, 0})), kTight);
    // 180° about x: y → −y, z → −z.
    Quaterniond x180{0, 1, 0, 0};
    EXPECT_LT(maxDifference(rotate(x180, Vec3d{0.3, 1, 2}), Vec3d{0.3, -1, -2}), kTight);
}

TEST(Quaternion, NotesIdentities) {
    RandomRotations random;
    for (int i = 0; i < 2000; ++i) {
        Quaterniond p = random.quaternion(), q = random.quaternion();
        Vec3d v = random.unitVector() * random.uniform(0.1, 10);
        double k = random.uniform(-5, 5);
        if (std::abs(k) < 0.1) k = 0.1;
        Vec3d rotated = rotate(q, v);
        double scale = length(v);
        // Rot_q(v) = Rot_−q(v) = Rot_kq(v).
        EXPECT_LT(maxDifference(rotate(-q, v), rotated), kTight * scale);
        EXPECT_LT(maxDifference(rotate(q * k, v), rotated), kTight * scale);
        // Rot_q(Rot_p(v)) = Rot_qp(v).
        EXPECT_LT(maxDifference(rotate(q, rotate(p, v)), rotate(q * p, v)), 4 * kTight * scale);
        // Rot_q⁻¹(Rot_q(v)) = v.
        EXPECT_LT(maxDifference(rotate(inverse(q), rotated), v), 4 * kTight * scale);
        // (pq)⁻¹ = q⁻¹ p⁻¹, also for non-unit quaternions.
        Quaterniond pk = p * 2.5, qk = q * 0.3;
        expectQuaternionNear(inverse(pk * qk), inverse(qk) * inverse(pk), 1e-14);
        // A rotation keeps length.
        EXPECT_NEAR(length(rotated), scale, kTight * scale);
    }
}

TEST(Quaternion, MatrixEqualsAxisAngleMatrix) {
    RandomRotations random;
    for (int i = 0; i < 2000; ++i) {
        Vec3d axis = random.unitVector();
        double angle = random.uniform(-kPi, kPi);
        Quaterniond q = quaternionFromAxisAngle(axis, angle);
        Mat3d fromQuaternion = quaternionToMatrix(q);
        // The notes' Â + cos θ (I − Â) + sin θ A*, here and (independently written) in
        // math/transforms.hpp.
        EXPECT_LT(maxDifference(fromQuaternion, axisAngleToMatrix(AxisAngled{angle, axis})), kTight);
        EXPECT_LT(maxDifference(fromQuaternion, rotationAxisAngle3(axis, angle)), kTight);
        // And the matrix does what q v q⁻¹ does.
        Vec3d v = random.unitVector();
        EXPECT_LT(maxDifference(fromQuaternion * v, rotate(q, v)), kTight);
        // Rot_kq: the matrix of a non-unit quaternion is the same rotation.
        EXPECT_LT(maxDifference(quaternionToMatrix(q * 7.0), fromQuaternion), kTight);
    }
}

TEST(Quaternion, NotesSlideMatrixHasThreeSignErrors) {
    Quaterniond q = unit(Quaterniond{0.8, 0.3, -0.4, 0.2});
    Mat3d slide = notesSlideMatrix(q), correct = axisAngleToMatrix(quaternionToAxisAngle(q));
    // The slide's matrix is symmetric, so it cannot be this (non-symmetric) rotation …
    EXPECT_EQ(slide, slide.transposed());
    EXPECT_GT(orthonormalityError(slide), 0.1);
    // … and it differs from the axis-angle matrix in exactly (0,2), (1,0) and (2,1), by the
    // sign of the s-term: the correct entries are 2xz + 2sy, 2xy + 2sz, 2yz + 2sx.
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            bool wrongEntry = (r == 0 && c == 2) || (r == 1 && c == 0) || (r == 2 && c == 1);
            if (wrongEntry) {
                EXPECT_GT(std::abs(slide(r, c) - correct(r, c)), 0.1) << r << "," << c;
            } else {
                EXPECT_NEAR(slide(r, c), correct(r, c), kTight) << r << "," << c;
            }
        }
    double s = q.s, x = q.v.x, y = q.v.y, z = q.v.z;
    EXPECT_NEAR(correct(0, 2), 2 * x * z + 2 * s * y, kTight);
    EXPECT_NEAR(correct(1, 0), 2 * x * y + 2 * s * z, kTight);
    EXPECT_NEAR(correct(2, 1), 2 * y * z + 2 * s * x, kTight);
}

TEST(Quaternion, FromMatrixEveryBranchAnd180Degrees) {
    RandomRotations random;
    auto check = [](Vec3d axis, double angle) {
        Mat3d m = rotationAxisAngle3(axis, angle);
        Quaterniond q = matrixToQuaternion(m);
        EXPECT_NEAR(length(q), 1.0, kTight);
        EXPECT_LT(maxDifference(quaternionToMatrix(q), m), kMatrixTolerance) << angle;
        // Same rotation as the hand-written [cos θ/2, sin θ/2 A] up to sign.
        Quaterniond expected = quaternionFromAxisAngle(normalize(axis), angle);
        double sign = dot(q, expected) < 0 ? -1.0 : 1.0;
        expectQuaternionNear(q * sign, expected, 1e-14);
    };
    // Exactly 180° about each axis and diagonals: the x, y, z branches.
    for (Vec3d axis : {Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}, Vec3d{1, 1, 0}, Vec3d{0, -1, 1},
                       Vec3d{1, 1, 1}})
        check(axis, kPi);
    for (int i = 0; i < 2000; ++i) {
        Vec3d axis = random.unitVector();
        check(axis, random.uniform(-kPi, kPi));
        check(axis, kPi - random.uniform(0, 1e-6));  // near 180°
        check(axis, random.uniform(-1e-8, 1e-8));    // tiny
    }
}

TEST(Quaternion, CanonicalSign) {
    EXPECT_EQ(canonicalQuaternion(Quaterniond{-0.6, 0, 0.8, 0}), (Quaterniond{0.6, 0, -0.8, 0}));
    EXPECT_EQ(canonicalQuaternion(Quaterniond{0.6, 0, -0.8, 0}), (Quaterniond{0.6, 0, -0.8, 0}));
    // s = 0: the first non-zero of x, y, z is positive; −0 becomes +0.
    EXPECT_EQ(canonicalQuaternion(Quaterniond{-0.0, 0, -1, 0}), (Quaterniond{0, 0, 1, 0}));
    EXPECT_EQ(canonicalQuaternion(Quaterniond{0, -0.6, 0.8, 0}), (Quaterniond{0, 0.6, -0.8, 0}));
    EXPECT_EQ(canonicalQuaternion(Quaterniond{0, 0, 0, -2}), (Quaterniond{0, 0, 0, 1}));
    EXPECT_FALSE(std::signbit(canonicalQuaternion(Quaterniond{-0.0, 0, 0, -1}).s));
    EXPECT_FALSE(std::signbit(canonicalQuaternion(Quaterniond{-1, 0, 0, 0}).v.x));
}

TEST(Quaternion, FloatInstantiation) {
    // Float tolerance: 16 ulps of 1 (1.9e-6): each result is a few products and sums of
    // numbers ≤ 1, each rounding by at most half an ulp.
    constexpr float kFloatTolerance = 16 * std::numeric_limits<float>::epsilon();
    RandomRotations random;
    for (int i = 0; i < 1000; ++i) {
        Quaternionf p(random.quaternion()), q(random.quaternion());
        Vec3f v(random.unitVector());
        EXPECT_LT(maxDifference(rotate(q, rotate(p, v)), rotate(q * p, v)), kFloatTolerance);
        EXPECT_LT(maxDifference(rotate(inverse(q), rotate(q, v)), v), kFloatTolerance);
        EXPECT_LT(maxDifference(quaternionToMatrix(q) * v, rotate(q, v)), kFloatTolerance);
        Mat3f m = quaternionToMatrix(q);
        EXPECT_LT(maxDifference(quaternionToMatrix(matrixToQuaternion(m)), m), kFloatTolerance);
        EXPECT_LT(maxDifference(Mat3d(m), quaternionToMatrix(Quaterniond(q))), kFloatTolerance);
    }
}
