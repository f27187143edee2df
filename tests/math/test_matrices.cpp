// Mat3 / Mat4 arithmetic against hand-computed values.
#include <gtest/gtest.h>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/transforms.hpp>

using namespace rasterpipe;

namespace {

void expectNear(const Mat4d& a, const Mat4d& b, double tolerance) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a(r, c), b(r, c), tolerance) << "at (" << r << ", " << c << ")";
}

Mat4d fromRows(std::initializer_list<double> values) {
    Mat4d m;
    auto it = values.begin();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = *it++;
    return m;
}

}  // namespace

TEST(Mat4, ProductMatchesHandComputation) {
    Mat4d a = fromRows({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
    Mat4d b = fromRows({2, 0, 0, 1, 0, 3, 0, 0, 0, 0, 4, 0, 1, 0, 0, 1});
    // Row 0 of a·b: (1·2 + 4·1, 2·3, 3·4, 1·1 + 4·1) = (6, 6, 12, 5).
    Mat4d expected = fromRows({6, 6, 12, 5, 18, 18, 28, 13, 30, 30, 44, 21, 42, 42, 60, 29});
    EXPECT_EQ(a * b, expected);
}

TEST(Mat4, ConcatenationAppliesRightmostFirst) {
    // Translate then rotate differs from rotate then translate; M = R · T applies T first.
    Mat4d t = translate(Vec3d{1, 0, 0});
    Mat4d r = rotateZ(std::numbers::pi / 2);
    Vec3d p = transformPoint(r * t, Vec3d{0, 0, 0});  // (1,0,0) rotated 90° about z: (0,1,0)
    EXPECT_NEAR(p.x, 0, 1e-15);
    EXPECT_NEAR(p.y, 1, 1e-15);
    Vec3d q = transformPoint(t * r, Vec3d{0, 0, 0});  // rotation of the origin, then +x
    EXPECT_NEAR(q.x, 1, 1e-15);
    EXPECT_NEAR(q.y, 0, 1e-15);
}

TEST(Mat4, GeneralInverseOfKnownMatrix) {
    // diag(2, 4, 5) with translation (1, 2, 3): inverse is diag(1/2, 1/4, 1/5), −(1/2, 2/4, 3/5).
    Mat4d m = fromRows({2, 0, 0, 1, 0, 4, 0, 2, 0, 0, 5, 3, 0, 0, 0, 1});
    Mat4d expected = fromRows({0.5, 0, 0, -0.5, 0, 0.25, 0, -0.5, 0, 0, 0.2, -0.6, 0, 0, 0, 1});
    expectNear(m.inverse(), expected, 1e-15);
    EXPECT_DOUBLE_EQ(m.determinant(), 40.0);
}

TEST(Mat4, GeneralInverseOfDenseMatrixIsTwoSided) {
    Mat4d m = fromRows({3, 1, -2, 4, 0.5, 2, 1, -1, 7, -3, 2, 0.25, 1, 1, 1, 5});
    expectNear(m * m.inverse(), Mat4d::identity(), 1e-13);
    expectNear(m.inverse() * m, Mat4d::identity(), 1e-13);
}

TEST(Mat4, SingularInverseIsZeroNotNaN) {
    Mat4d m = fromRows({1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1});
    EXPECT_EQ(m.determinant(), 0.0);
    EXPECT_EQ(m.inverse(), Mat4d());
}

TEST(Mat4, RigidInverseEqualsGeneralInverse) {
    Mat4d rigid = translate(Vec3d{3, -2, 7}) * rotateAxisAngle(Vec3d{1, 2, 3}, 0.7);
    expectNear(rigid.rigidInverse(), rigid.inverse(), 1e-14);
}

TEST(Mat4, TransposeAndColumnMajorRead) {
    const double columnMajor[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    Mat4d m = Mat4d::fromColumnMajor(columnMajor);
    EXPECT_EQ(m(0, 3), 13);  // glTF's translation sits in elements 12..14
    EXPECT_EQ(m(3, 0), 4);
    EXPECT_EQ(m.transposed()(3, 0), 13);
}

TEST(Mat4, FloatInstantiationAgrees) {
    Mat4f m = Mat4f(translate(Vec3d{1, 2, 3}) * rotateX(0.3));
    Mat4f product = m * m.inverse();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(product(r, c), r == c ? 1.0f : 0.0f, 1e-6f);
}

TEST(Mat3, DeterminantInverseAndNormalMatrix) {
    Mat3d m = Mat3d::fromRows({2, 0, 0}, {0, 3, 0}, {1, 0, 1});
    EXPECT_DOUBLE_EQ(m.determinant(), 6.0);
    Mat3d product = m * m.inverse();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(product(r, c), r == c ? 1 : 0, 1e-15);
    // Non-uniform scale (1, 2, 1): the normal of the plane x = y, (1,−1,0)/√2, becomes
    // proportional to (1, −1/2, 0) under the inverse transpose, not (1, −2, 0).
    Mat3d n = normalMatrix(scale(Vec3d{1, 2, 1}));
    Vec3d normal = n * Vec3d{1, -1, 0};
    EXPECT_DOUBLE_EQ(normal.x, 1.0);
    EXPECT_DOUBLE_EQ(normal.y, -0.5);
}

TEST(Vec, LengthSurvivesTinyAndHugeComponents) {
    // √(v·v) would give 0 and ∞ here.
    EXPECT_DOUBLE_EQ(length(Vec3d{3e-200, 4e-200, 0}), 5e-200);
    EXPECT_DOUBLE_EQ(length(Vec3d{3e200, 0, 4e200}), 5e200);
    Vec3d n = normalize(Vec3d{0, 1e-170, 1e-170});
    EXPECT_NEAR(n.y, std::sqrt(0.5), 1e-15);
    EXPECT_FLOAT_EQ(length(Vec2f{3e-30f, 4e-30f}), 5e-30f);
    EXPECT_EQ(length(Vec4d{0, 0, 0, 0}), 0.0);
    EXPECT_DOUBLE_EQ(length(Vec3d{1, 2, 2}), 3.0);
}
