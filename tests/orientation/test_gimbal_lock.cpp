// Gimbal lock: the notes' ε experiment on fixed-xyz (0, 90, 0), and the diagnosis for every
// order, checked against rotations computed independently of the report.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/conversions.hpp>
#include <rasterpipe/orientation/gimbal_lock.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;

namespace {

constexpr double kPi = std::numbers::pi;

// The rotation that takes orientation `from` to `to`, expressed in world axes: to · fromᵀ.
AxisAngled change(const Mat3d& from, const Mat3d& to) { return matrixToAxisAngle(to * from.transposed()); }

Mat3d fixedXyzDegrees(double a, double b, double c) {
    // Independent of the library: the notes' product Rz(γ) Ry(β) Rx(α).
    return rotationZ3(radians(c)) * rotationY3(radians(b)) * rotationX3(radians(a));
}

}  // namespace

TEST(GimbalLock, NotesEpsilonExperiment) {
    // "What do these epsilon rotations do?" at fixed-xyz (0, 90, 0).
    const Mat3d base = fixedXyzDegrees(0, 90, 0);
    for (double epsilon : {1.0, 1e-3}) {
        for (double sign : {1.0, -1.0}) {
            double e = sign * epsilon;
            AxisAngled alpha = change(base, fixedXyzDegrees(e, 90, 0));
            AxisAngled beta = change(base, fixedXyzDegrees(0, 90 + e, 0));
            AxisAngled gamma = change(base, fixedXyzDegrees(0, 90, e));
            // Each changes the orientation by |ε| …
            EXPECT_NEAR(degrees(alpha.angle), epsilon, 1e-9);
            EXPECT_NEAR(degrees(beta.angle), epsilon, 1e-9);
            EXPECT_NEAR(degrees(gamma.angle), epsilon, 1e-9);
            // … (0 ± ε, 90, 0) turns about the world z (in the −z sense for +ε),
            // (0, 90 ± ε, 0) about the world y, (0, 90, 0 ± ε) about the world z again:
            EXPECT_LT(maxDifference(alpha.axis, Vec3d{0, 0, -sign}), 1e-9);
            EXPECT_LT(maxDifference(beta.axis, Vec3d{0, sign, 0}), 1e-9);
            EXPECT_LT(maxDifference(gamma.axis, Vec3d{0, 0, sign}), 1e-9);
        }
    }
    // The α and γ changes cancel: (ε, 90, ε) is (0, 90, 0) — only γ − α matters, and no ε
    // turns the orientation about the world x axis.
    EXPECT_LT(maxDifference(fixedXyzDegrees(7, 90, 7), base), 1e-15);

    GimbalLockReport<double> report = analyzeGimbalLock(FixedAnglesd{{0, 1, 2}, {0, kPi / 2, 0}});
    EXPECT_TRUE(report.atLock);
    EXPECT_TRUE(report.nearLock);
    EXPECT_FALSE(report.sumMatters);  // difference
    EXPECT_LT(maxDifference(report.angleAxes[0], Vec3d{0, 0, -1}), 1e-15);
    EXPECT_LT(maxDifference(report.angleAxes[1], Vec3d{0, 1, 0}), 1e-15);
    EXPECT_LT(maxDifference(report.angleAxes[2], Vec3d{0, 0, 1}), 1e-15);
    EXPECT_NEAR(report.conditioning, 0.0, 1e-15);
    std::string text = describeGimbalLock(report, "fixed-xyz", Vec3d{0, 90, 0});
    EXPECT_NE(text.find("at gimbal lock"), std::string::npos) << text;
    EXPECT_NE(text.find("difference"), std::string::npos) << text;
    EXPECT_NE(text.find("(0, 0, 1)"), std::string::npos) << text;
    EXPECT_NE(text.find("(1, 0, 0)"), std::string::npos) << text;  // the lost direction

    // Away from lock all three directions are independent.
    GimbalLockReport<double> free = analyzeGimbalLock(FixedAnglesd{{0, 1, 2}, {0, 0, 0}});
    EXPECT_FALSE(free.nearLock);
    EXPECT_NEAR(free.degreesFromLock, 90, 1e-12);
    EXPECT_NEAR(std::abs(free.conditioning), 1, 1e-15);
    GimbalLockReport<double> near = analyzeGimbalLock(FixedAnglesd{{0, 1, 2}, {0, radians(87.0), 0}});
    EXPECT_TRUE(near.nearLock);
    EXPECT_FALSE(near.atLock);
    EXPECT_NEAR(near.degreesFromLock, 3, 1e-9);
    std::string nearText = describeGimbalLock(near, "fixed-xyz", Vec3d{0, 87, 0});
    EXPECT_NE(nearText.find("3° from gimbal lock"), std::string::npos) << nearText;
    // Repeated-axis orders lock at 0° and 180°: euler-zxz (30, 0, 40) is Rz(70).
    GimbalLockReport<double> zxz = analyzeGimbalLock(EulerAnglesd{{2, 0, 2}, {radians(30.0), 0, radians(40.0)}});
    EXPECT_TRUE(zxz.atLock);
    EXPECT_TRUE(zxz.sumMatters);
}

TEST(GimbalLock, ReportMatchesFiniteDifferencesInEveryOrder) {
    RandomRotations random;
    const double h = 1e-7;
    for (AxisOrder order : kAllAxisOrders) {
        for (int i = 0; i < 50; ++i) {
            Vec3d angles{random.uniform(-kPi, kPi), random.uniform(-kPi, kPi), random.uniform(-kPi, kPi)};
            for (int kind = 0; kind < 2; ++kind) {
                auto build = [&](Vec3d a) {
                    return kind == 0 ? fixedAnglesToMatrix(FixedAnglesd{order, a}) : eulerAnglesToMatrix(EulerAnglesd{order, a});
                };
                GimbalLockReport<double> report = kind == 0 ? analyzeGimbalLock(FixedAnglesd{order, angles})
                                                            : analyzeGimbalLock(EulerAnglesd{order, angles});
                Mat3d base = build(angles);
                for (int k = 0; k < 3; ++k) {
                    Vec3d moved = angles;
                    moved[static_cast<std::size_t>(k)] += h;
                    Vec3d omega = matrixToExpmap(build(moved) * base.transposed()) / h;
                    EXPECT_LT(maxDifference(omega, report.angleAxes[k]), 1e-6) << axisOrderName(order) << kind << k;
                }
                double expected = order.repeatsAxis() ? std::abs(std::sin(angles.y)) : std::abs(std::cos(angles.y));
                EXPECT_NEAR(std::abs(report.conditioning), expected, 1e-14);
            }
        }
    }
}

TEST(GimbalLock, EveryOrderLocksWhereDocumented) {
    for (AxisOrder order : kAllAxisOrders) {
        for (double lock : order.repeatsAxis() ? std::vector<double>{0, kPi} : std::vector<double>{kPi / 2, -kPi / 2}) {
            for (int kind = 0; kind < 2; ++kind) {
                Vec3d angles{0.4, lock, -1.1};
                GimbalLockReport<double> report = kind == 0 ? analyzeGimbalLock(FixedAnglesd{order, angles})
                                                            : analyzeGimbalLock(EulerAnglesd{order, angles});
                EXPECT_TRUE(report.atLock) << axisOrderName(order);
                EXPECT_NEAR(std::abs(dot(report.angleAxes[0], report.angleAxes[2])), 1.0, 1e-15);
                // Independent check of "sum or difference": moving the 1st angle by +d and the 3rd
                // by ∓d (so the sum / difference stays) leaves the rotation unchanged.
                auto build = [&](Vec3d a) {
                    return kind == 0 ? fixedAnglesToMatrix(FixedAnglesd{order, a}) : eulerAnglesToMatrix(EulerAnglesd{order, a});
                };
                double d = 0.3;
                Vec3d moved{angles.x + d, angles.y, angles.z + (report.sumMatters ? -d : d)};
                EXPECT_LT(maxDifference(build(moved), build(angles)), 1e-15) << axisOrderName(order) << kind;
            }
        }
    }
}
