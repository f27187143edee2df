// Orthonormalization: both methods restore orthonormality to 1e-12 and stay close to the
// input; the polar one is the nearest rotation (RᵀM symmetric), the notes' one keeps x.
#include <gtest/gtest.h>

#include <cmath>

#include <rasterpipe/orientation/orthonormalize.hpp>
#include <rasterpipe/orientation/quaternion.hpp>

#include "test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::maxDifference;
using rasterpipe::testing::RandomRotations;

namespace {
constexpr double kOrthonormal = 1e-12;  // the requirement
}

TEST(Orthonormalize, BothMethodsRestoreOrthonormality) {
    RandomRotations random;
    for (double noise : {1e-2, 1e-6, 1e-12}) {
        for (int i = 0; i < 1000; ++i) {
            Mat3d rotation = quaternionToMatrix(random.quaternion());
            Mat3d drifted = rotation;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) drifted(r, c) += random.uniform(-noise, noise);
            ASSERT_GT(orthonormalityError(drifted), 0.0);
            for (const Mat3d& repaired : {orthonormalizeByCrossProducts(drifted), orthonormalizePolar(drifted)}) {
                EXPECT_LT(orthonormalityError(repaired), kOrthonormal);
                EXPECT_GT(repaired.determinant(), 0.0);
                // Close to where it was: within a few times the noise.
                EXPECT_LT(maxDifference(repaired, rotation), 10 * noise + 1e-14);
            }
            // The notes' method keeps the direction of the first column.
            Vec3d x = orthonormalizeByCrossProducts(drifted).column(0);
            EXPECT_LT(maxDifference(x, normalize(drifted.column(0))), 1e-15);
            // The polar factor R of M = R H has H = RᵀM symmetric (nearest rotation).
            Mat3d polar = orthonormalizePolar(drifted);
            Mat3d h = polar.transposed() * drifted;
            EXPECT_LT(maxDifference(h, h.transposed()), 1e-13);
        }
    }
    // A matrix that is scaled, not just perturbed, still comes back orthonormal.
    Mat3d scaled = quaternionToMatrix(unit(Quaterniond{1, 2, 3, 4})) * 3.0;
    EXPECT_LT(orthonormalityError(orthonormalizeByCrossProducts(scaled)), kOrthonormal);
    EXPECT_LT(orthonormalityError(orthonormalizePolar(scaled)), kOrthonormal);
    EXPECT_LT(maxDifference(orthonormalizePolar(scaled), quaternionToMatrix(unit(Quaterniond{1, 2, 3, 4}))), 1e-14);
}

TEST(Orthonormalize, FloatRestoresToFloatRounding) {
    // Float: orthonormal to 8 ulps of 1 after orthonormalization (the result's entries are
    // normalized cross products, each a few roundings).
    constexpr float kFloatTolerance = 8 * std::numeric_limits<float>::epsilon();
    RandomRotations random;
    for (int i = 0; i < 1000; ++i) {
        Mat3f drifted(quaternionToMatrix(random.quaternion()));
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) drifted(r, c) += float(random.uniform(-1e-3, 1e-3));
        EXPECT_LT(orthonormalityError(orthonormalizeByCrossProducts(drifted)), kFloatTolerance);
        EXPECT_LT(orthonormalityError(orthonormalizePolar(drifted)), kFloatTolerance);
    }
}
