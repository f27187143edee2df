// SPEC strings and JSON-scene values: parsing against hand-computed matrices, every error,
// the canonical output rules, and round trips through every one of the 28 representations
// at degree precision, including gimbal lock, 1e-7° from it, 180° and tiny angles.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>
#include <rasterpipe/orientation/spec.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMatrixTolerance = 1e-12;  // the round-trip requirement

std::string problemOf(const std::string& spec) {
    try {
        parseOrientationSpec(spec);
    } catch (const InputError& error) {
        EXPECT_EQ(error.file(), "");
        return error.problem();
    }
    return "(no error)";
}

// Every representation's canonical values, fed back as a SPEC, give the same rotation.
void expectRoundTripThroughEveryRepresentation(const Orientation& orientation, const std::string& label) {
    for (const Representation& representation : allRepresentations()) {
        std::vector<double> values = representationValues(orientation, representation);
        for (double v : values) ASSERT_TRUE(std::isfinite(v)) << label << " " << representationName(representation);
        Orientation back = orientationFromValues(representation, values);
        EXPECT_LT(maxDifference(back.matrix, orientation.matrix), kMatrixTolerance)
            << label << " via " << representationName(representation);
        EXPECT_LT(maxDifference(quaternionToMatrix(back.quaternion), orientation.matrix), kMatrixTolerance)
            << label << " via " << representationName(representation) << " (quaternion)";
    }
}

}  // namespace

TEST(Spec, ParsesEveryFormToTheHandComputedMatrix) {
    // All of these are 90° about z: x ↦ y, y ↦ −x.
    const Mat3d z90 = Mat3d::fromRows({0, -1, 0}, {1, 0, 0}, {0, 0, 1});
    for (const char* spec : {"matrix:0,-1,0,1,0,0,0,0,1", "quat:0.7071067811865476,0,0,0.7071067811865476",
                             "quat:2,0,0,2", "axis-angle:90,0,0,1", "axis-angle:-90,0,0,-5", "expmap:0,0,1.5707963267948966",
                             "fixed-xyz:0,0,90", "euler-zyx:90,0,0", "euler-zxz:90,0,0", "fixed-zyz:45,0,45",
                             " fixed-xyz : 0 , 0 , +90 ", "axis-angle:450,0,0,1"}) {
        EXPECT_LT(maxDifference(parseOrientationSpec(spec), z90), 1e-15) << spec;
    }
    // Degree input is exact at quarter turns.
    EXPECT_EQ(parseOrientationSpec("fixed-xyz:0,90,0"), Mat3d::fromRows({0, 0, 1}, {0, 1, 0}, {-1, 0, 0}));
    EXPECT_EQ(parseOrientationSpec("axis-angle:180,0,0,1"), Mat3d::fromRows({-1, 0, 0}, {0, -1, 0}, {0, 0, 1}));
    // A generic case against transforms.hpp: fixed-xyz (10, 20, 30) = Rz(30) Ry(20) Rx(10).
    Mat3d expected = rotationZ3(radians(30.0)) * rotationY3(radians(20.0)) * rotationX3(radians(10.0));
    EXPECT_LT(maxDifference(parseOrientationSpec("fixed-xyz:10,20,30"), expected), 1e-15);
    // The scene loader's form.
    EXPECT_LT(maxDifference(orientationMatrixFromValues("euler-xyz", {10, 20, 30}),
                            rotationX3(radians(10.0)) * rotationY3(radians(20.0)) * rotationZ3(radians(30.0))),
              1e-15);
    EXPECT_EQ(orientationMatrixFromValues("quat", {1, 0, 0, 0}), Mat3d::identity());
}

TEST(Spec, RejectsBadInputWithAClearProblem) {
    auto contains = [](const std::string& text, const std::string& part) {
        return text.find(part) != std::string::npos;
    };
    EXPECT_TRUE(contains(problemOf("fixed-xyz"), "expected REPR:NUMBERS"));
    EXPECT_TRUE(contains(problemOf("rodrigues:1,2,3"), "unknown representation 'rodrigues'"));
    EXPECT_TRUE(contains(problemOf("fixed-xxy:1,2,3"), "unknown axis order 'xxy'"));
    EXPECT_TRUE(contains(problemOf("euler-xyzx:1,2,3"), "unknown axis order"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1,2"), "expects 3 numbers, got 2"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1,2,3,4"), "expects 3 numbers, got 4"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1,,3"), "comma-separated"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1,2,abc"), "'abc' is not a number"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1,2,3x"), "'3x' is not a number"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1,2,+-3"), "'+-3' is not a number"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1,2,0x10"), "'0x10' is not a number"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1,nan,3"), "NaN or infinite"));
    EXPECT_TRUE(contains(problemOf("quat:inf,0,0,0"), "NaN or infinite"));
    EXPECT_TRUE(contains(problemOf("fixed-xyz:1e999,0,0"), "out of range"));
    EXPECT_TRUE(contains(problemOf("quat:0,0,0,0"), "zero quaternion"));
    EXPECT_TRUE(contains(problemOf("axis-angle:30,0,0,0"), "axis is zero"));
    EXPECT_TRUE(contains(problemOf("matrix:1,0,0,0,1,0,0,0,-1"), "reflection"));
    EXPECT_TRUE(contains(problemOf("matrix:0,0,0,0,0,0,0,0,0"), "not a rotation"));
    EXPECT_TRUE(contains(problemOf("matrix:1,0,0,0,1,0,0,0,1.00001"), "exceeds 1e-6"));
    EXPECT_TRUE(contains(problemOf("matrix:1,0,0,0,1,0,0,0"), "expects 9 numbers"));
    EXPECT_TRUE(contains(problemOf("matrix:1,0,0,0,1,0,0,0,nan"), "NaN"));
    EXPECT_THROW(orientationMatrixFromValues("euler-xyz", {1, 2}), InputError);
    EXPECT_THROW(orientationMatrixFromValues("Euler-XYZ", {1, 2, 3}), InputError);
    // Within the 1e-6 tolerance a matrix is accepted and made exactly orthonormal.
    Mat3d nearly = parseOrientationSpec("matrix:1,0,0,0,1,0,0,0,1.0000004");
    EXPECT_LT(orthonormalityError(nearly), 1e-15);
}

TEST(Spec, CanonicalOutputRules) {
    auto values = [](const std::string& spec, const std::string& repr) {
        return representationValues(parseOrientation(spec), parseRepresentation(repr));
    };
    // quat: unit, s ≥ 0.
    EXPECT_EQ(values("quat:-2,0,0,0", "quat"), (std::vector<double>{1, 0, 0, 0}));
    std::vector<double> q = values("quat:-1,1,1,1", "quat");
    EXPECT_NEAR(q[0], 0.5, 1e-16);
    EXPECT_NEAR(q[1], -0.5, 1e-16);
    // s = 0: first non-zero of x, y, z positive — the same output for A and −A at 180°.
    EXPECT_EQ(values("axis-angle:180,0,0,-1", "quat"), (std::vector<double>{0, 0, 0, 1}));
    EXPECT_EQ(values("axis-angle:180,0,0,1", "quat"), (std::vector<double>{0, 0, 0, 1}));
    EXPECT_EQ(values("quat:0,0,-3,4", "quat"), (std::vector<double>{0, 0, 0.6, -0.8}));
    EXPECT_EQ(values("axis-angle:180,0,-1,0", "axis-angle"), (std::vector<double>{180, 0, 1, 0}));
    EXPECT_EQ(values("matrix:-1,0,0,0,1,0,0,0,-1", "axis-angle"), (std::vector<double>{180, 0, 1, 0}));
    // axis-angle: degrees in [0, 180]; identity has axis (1, 0, 0).
    EXPECT_EQ(values("fixed-xyz:0,0,0", "axis-angle"), (std::vector<double>{0, 1, 0, 0}));
    std::vector<double> aa = values("axis-angle:270,0,0,1", "axis-angle");
    EXPECT_NEAR(aa[0], 90, 1e-12);
    EXPECT_EQ(aa[3], -1.0);
    // expmap: norm ≤ π.
    std::vector<double> r = values("axis-angle:180,1,0,0", "expmap");
    EXPECT_EQ(r, (std::vector<double>{kPi, 0, 0}));
    // Angles: middle in [−90, 90] / [0, 180], outer in (−180, 180].
    EXPECT_EQ(values("fixed-xyz:0,90,0", "fixed-xyz"), (std::vector<double>{0, 90, 0}));
    EXPECT_EQ(values("fixed-xyz:180,0,0", "fixed-xyz"), (std::vector<double>{180, 0, 0}));
    EXPECT_EQ(values("fixed-xyz:-180,0,0", "fixed-xyz"), (std::vector<double>{180, 0, 0}));
    std::vector<double> zxz = values("euler-zxz:10,-30,20", "euler-zxz");  // middle made positive
    EXPECT_NEAR(zxz[0], -170, 1e-12);
    EXPECT_NEAR(zxz[1], 30, 1e-12);
    EXPECT_NEAR(zxz[2], -160, 1e-12);
    // No negative zeros anywhere.
    for (const Representation& representation : allRepresentations())
        for (double v : representationValues(parseOrientation("axis-angle:180,0,0,-1"), representation))
            EXPECT_FALSE(v == 0 && std::signbit(v)) << representationName(representation);
}

TEST(Spec, ComposeAppliesBFirstAndSlerpTakesTheShortArc) {
    Orientation a = parseOrientation("fixed-xyz:0,0,90"), b = parseOrientation("fixed-xyz:90,0,0");
    Orientation ab = compose(a, b);
    // By hand: b = Rx(90) takes y to z, then a = Rz(90) leaves z alone: y ↦ z.
    EXPECT_LT(maxDifference(ab.matrix * Vec3d{0, 1, 0}, Vec3d{0, 0, 1}), 1e-15);
    EXPECT_LT(maxDifference(quaternionToMatrix(ab.quaternion), ab.matrix), 1e-15);
    Orientation halfway = slerp(parseOrientation("quat:1,0,0,0"), parseOrientation("axis-angle:270,0,0,1"), 0.5);
    std::vector<double> aa = representationValues(halfway, parseRepresentation("axis-angle"));
    EXPECT_NEAR(aa[0], 45, 1e-12);
    EXPECT_NEAR(aa[3], -1, 1e-15);
}

TEST(Spec, RoundTripThroughEveryRepresentation) {
    RandomRotations random;
    for (int i = 0; i < 300; ++i) {
        Quaterniond q = random.quaternion();
        std::vector<double> values = {q.s, q.v.x, q.v.y, q.v.z};
        expectRoundTripThroughEveryRepresentation(orientationFromValues(parseRepresentation("quat"), values), "random");
        Vec3d axis = random.unitVector();
        for (double angle : {180.0, 180.0 - 1e-7, 1e-7, 1e-12, 0.0})
            expectRoundTripThroughEveryRepresentation(
                orientationFromValues(parseRepresentation("axis-angle"), {angle, axis.x, axis.y, axis.z}),
                "axis-angle " + std::to_string(angle));
    }
}

TEST(Spec, RoundTripAtAndNearGimbalLockInEveryOrder) {
    RandomRotations random;
    for (const Representation& representation : allRepresentations()) {
        if (representation.kind != Representation::Kind::Fixed && representation.kind != Representation::Kind::Euler)
            continue;
        std::vector<double> locks = representation.order.repeatsAxis() ? std::vector<double>{0, 180}
                                                                        : std::vector<double>{-90, 90};
        for (double lock : locks)
            for (double offset : {0.0, 1e-7, -1e-7, 1e-9}) {
                for (int i = 0; i < 20; ++i) {
                    std::vector<double> angles = {random.uniform(-180, 180), lock + offset, random.uniform(-180, 180)};
                    Orientation orientation = orientationFromValues(representation, angles);
                    expectRoundTripThroughEveryRepresentation(orientation, representationName(representation));
                    // Its own canonical triple: the documented ranges.
                    std::vector<double> canonical = representationValues(orientation, representation);
                    EXPECT_GT(canonical[0], -180);
                    EXPECT_LE(canonical[0], 180);
                    EXPECT_GT(canonical[2], -180);
                    EXPECT_LE(canonical[2], 180);
                    EXPECT_GE(canonical[1], representation.order.repeatsAxis() ? 0 : -90);
                    EXPECT_LE(canonical[1], representation.order.repeatsAxis() ? 180 : 90);
                }
            }
    }
}
