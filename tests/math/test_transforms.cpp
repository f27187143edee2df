// The basic TMs against hand-computed matrices and known images of points.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/transforms.hpp>

using namespace rasterpipe;

namespace {
constexpr double kPi = std::numbers::pi;

void expectPointNear(Vec3d actual, Vec3d expected, double tolerance = 1e-14) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}
}  // namespace

TEST(Transforms, TranslateAndScale) {
    expectPointNear(transformPoint(translate(Vec3d{1, 2, 3}), Vec3d{1, 1, 1}), {2, 3, 4});
    expectPointNear(transformDirection(translate(Vec3d{1, 2, 3}), Vec3d{1, 1, 1}), {1, 1, 1});
    expectPointNear(transformPoint(scale(Vec3d{2, -1, 0.5}), Vec3d{1, 1, 1}), {2, -1, 0.5});
}

TEST(Transforms, RotationsAreTheNotesMatrices) {
    // Rx(90°): y → z, z → −y.  Ry(90°): z → x, x → −z.  Rz(90°): x → y, y → −x.
    expectPointNear(transformPoint(rotateX(kPi / 2), Vec3d{0, 1, 0}), {0, 0, 1});
    expectPointNear(transformPoint(rotateX(kPi / 2), Vec3d{0, 0, 1}), {0, -1, 0});
    expectPointNear(transformPoint(rotateY(kPi / 2), Vec3d{0, 0, 1}), {1, 0, 0});
    expectPointNear(transformPoint(rotateY(kPi / 2), Vec3d{1, 0, 0}), {0, 0, -1});
    expectPointNear(transformPoint(rotateZ(kPi / 2), Vec3d{1, 0, 0}), {0, 1, 0});
    expectPointNear(transformPoint(rotateZ(kPi / 2), Vec3d{0, 1, 0}), {-1, 0, 0});
    // Entry check against the slide: Ry(β) has +sin β at (0, 2) and −sin β at (2, 0).
    Mat3d ry = rotationY3(0.25);
    EXPECT_DOUBLE_EQ(ry(0, 2), std::sin(0.25));
    EXPECT_DOUBLE_EQ(ry(2, 0), -std::sin(0.25));
}

TEST(Transforms, AxisAngleMatchesAxisRotations) {
    for (double angle : {-2.0, -0.5, 0.0, 0.3, 1.0, 3.0}) {
        Mat3d x = rotationAxisAngle3(Vec3d{1, 0, 0}, angle), rx = rotationX3(angle);
        Mat3d y = rotationAxisAngle3(Vec3d{0, 2, 0}, angle), ry = rotationY3(angle);
        Mat3d z = rotationAxisAngle3(Vec3d{0, 0, -1}, -angle), rz = rotationZ3(angle);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(x(r, c), rx(r, c), 1e-15);
                EXPECT_NEAR(y(r, c), ry(r, c), 1e-15);
                EXPECT_NEAR(z(r, c), rz(r, c), 1e-15);
            }
    }
}

TEST(Transforms, AxisAngleAboutDiagonalPermutesAxes) {
    // 120° about (1,1,1) maps x → y → z → x: an independent check of the formula.
    Mat3d r = rotationAxisAngle3(Vec3d{1, 1, 1}, 2 * kPi / 3);
    Vec3d p = r * Vec3d{1, 0, 0};
    EXPECT_NEAR(p.x, 0, 1e-15);
    EXPECT_NEAR(p.y, 1, 1e-15);
    EXPECT_NEAR(p.z, 0, 1e-15);
}

TEST(Transforms, Shear) {
    expectPointNear(transformPoint(shear(2.0, 0.0, 0.0, 0.0, 0.0, 0.0), Vec3d{1, 1, 0}), {3, 1, 0});
    expectPointNear(transformPoint(shear(0.0, 0.0, 0.0, 0.0, 1.0, -1.0), Vec3d{1, 2, 3}), {1, 2, 2});
}

TEST(Transforms, LookAtMapsEyeToOriginAndTargetToMinusZ) {
    Vec3d eye{3, 4, 5}, target{1, 2, -1};
    Mat4d view = lookAt(eye, target, Vec3d{0, 1, 0});
    expectPointNear(transformPoint(view, eye), {0, 0, 0}, 1e-14);
    Vec3d t = transformPoint(view, target);
    EXPECT_NEAR(t.x, 0, 1e-14);
    EXPECT_NEAR(t.y, 0, 1e-14);
    EXPECT_NEAR(t.z, -length(eye - target), 1e-14);
    // Up stays up: a point above the eye has positive eye-space y.
    EXPECT_GT(transformPoint(view, eye + Vec3d{0, 1, 0}).y, 0);
}

TEST(Transforms, PerspectiveMapsNearAndFarToNdcEnds) {
    double n = 0.5, f = 20;
    Mat4d p = perspective(radians(60.0), 2.0, n, f);
    Vec4d nearPoint = p * Vec4d{0, 0, -n, 1};
    Vec4d farPoint = p * Vec4d{0, 0, -f, 1};
    EXPECT_NEAR(nearPoint.z / nearPoint.w, -1, 1e-14);
    EXPECT_NEAR(farPoint.z / farPoint.w, 1, 1e-14);
    EXPECT_DOUBLE_EQ(nearPoint.w, n);  // w carries −z_eye for the divide
    // The top of the frustum at the near plane, y = n·tan(30°), lands on NDC y = 1.
    Vec4d top = p * Vec4d{0, n * std::tan(radians(30.0)), -n, 1};
    EXPECT_NEAR(top.y / top.w, 1, 1e-14);
    // Aspect 2: x = 2·n·tan(30°) lands on NDC x = 1.
    Vec4d right = p * Vec4d{2 * n * std::tan(radians(30.0)), 0, -n, 1};
    EXPECT_NEAR(right.x / right.w, 1, 1e-14);
    // Hand-computed entries: (f+n)/(n−f) and 2fn/(n−f).
    EXPECT_DOUBLE_EQ(p(2, 2), (f + n) / (n - f));
    EXPECT_DOUBLE_EQ(p(2, 3), 2 * f * n / (n - f));
    EXPECT_EQ(p(3, 2), -1);
}

TEST(Transforms, InfinitePerspectiveIsTheLimit) {
    Mat4d finite = perspective(1.0, 1.5, 0.1, 1e12);
    Mat4d infinite = perspectiveInfinite(1.0, 1.5, 0.1);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(finite(r, c), infinite(r, c), 1e-9);
    Vec4d far = infinite * Vec4d{0, 0, -1e30, 1};
    EXPECT_LE(far.z, far.w);  // never beyond the far plane
}

TEST(Transforms, OrthographicMapsBoxToCube) {
    Mat4d o = orthographic(-2.0, 4.0, -1.0, 1.0, 1.0, 11.0);
    expectPointNear(transformPoint(o, Vec3d{-2, -1, -1}), {-1, -1, -1});
    expectPointNear(transformPoint(o, Vec3d{4, 1, -11}), {1, 1, 1});
}

TEST(Transforms, ViewportPutsRowZeroAtTop) {
    Mat4d v = viewport(640.0, 480.0);
    expectPointNear(transformPoint(v, Vec3d{-1, 1, -1}), {0, 0, 0});    // top-left, near
    expectPointNear(transformPoint(v, Vec3d{1, -1, 1}), {640, 480, 1});  // bottom-right, far
    expectPointNear(transformPoint(v, Vec3d{0, 0, 0}), {320, 240, 0.5});
}

TEST(Angles, DegreesAndRadians) {
    EXPECT_DOUBLE_EQ(radians(180.0), kPi);
    EXPECT_DOUBLE_EQ(degrees(kPi / 2), 90.0);
    EXPECT_FLOAT_EQ(radians(90.0f), std::numbers::pi_v<float> / 2);
}
