// Perspective-correct interpolation against the analytic answer: intersect each pixel's
// view ray with the triangle's plane in eye space and interpolate there.
#include <gtest/gtest.h>

#include <cmath>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

using namespace rasterpipe;

namespace {

constexpr int kSize = 64;
constexpr double kFovY = 1.0;

// Solves the 3×3 system [a b c] · x = d by Cramer's rule.
Vec3d solve(Vec3d a, Vec3d b, Vec3d c, Vec3d d) {
    double det = dot(a, cross(b, c));
    return {dot(d, cross(b, c)) / det, dot(a, cross(d, c)) / det, dot(a, cross(b, d)) / det};
}

struct Fixture {
    Vec3d eye[3] = {{-0.8, -0.6, -2}, {3, -2, -8}, {0, 1, -3}};  // strongly receding, inside the frustum
    float u[3] = {0, 1, 0.25f};
    TriangleSetup setup;

    Fixture() {
        Mat4d projection = perspective(kFovY, 1.0, 0.5, 50.0);
        ClipSpaceTriangle clip;
        for (int i = 0; i < 3; ++i) {
            clip.vertices[i].position = projection * Vec4d(eye[i], 1.0);
            clip.vertices[i].varyings.values[kVaryingTexcoordU] = u[i];
        }
        ClippedPolygon clipped = clipToFrustum(clip);
        EXPECT_TRUE(clipped.triviallyAccepted);
        ScreenPolygon screen = mapNdcToScreen(divideByW(clipped), Viewport{kSize, kSize});
        std::array<ScreenTriangle, kMaxPolygonTriangles> pieces;
        EXPECT_EQ(triangulatePolygon(screen, pieces), 1);
        setup = setupTriangle(pieces[0]);
    }

    // u where the ray through pixel centre (x, y) meets the triangle's plane.
    double analyticU(int x, int y) const {
        double t = std::tan(kFovY / 2);
        Vec3d ray{((x + 0.5) / kSize * 2 - 1) * t, (1 - (y + 0.5) / kSize * 2) * t, -1};
        // P0 + s (P1 − P0) + r (P2 − P0) = k · ray
        Vec3d sol = solve(eye[1] - eye[0], eye[2] - eye[0], -ray, -eye[0]);
        return u[0] + sol.x * (u[1] - u[0]) + sol.y * (u[2] - u[0]);
    }
};

}  // namespace

TEST(PerspectiveCorrect, AttributesMatchTheRayPlaneIntersection) {
    Fixture f;
    ASSERT_GT(f.setup.doubleArea, 0);
    int checked = 0;
    double worstAffineError = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            FixedPoint2 centre = samplePosition(x, y, 0, 0);
            if (!coversPoint(f.setup, centre)) continue;
            Vec3d lambda = barycentricAt(f.setup, centre);
            double expected = f.analyticU(x, y);
            double actual = interpolateVaryings(f.setup, lambda).values[kVaryingTexcoordU];
            // Float varyings, and vertices snapped to 1/256 px: 1e-4 is ~40× the observed error.
            EXPECT_NEAR(actual, expected, 1e-4) << "pixel " << x << "," << y;
            double affine = lambda.x * f.setup.vertices[0].varyings.values[kVaryingTexcoordU] +
                            lambda.y * f.setup.vertices[1].varyings.values[kVaryingTexcoordU] +
                            lambda.z * f.setup.vertices[2].varyings.values[kVaryingTexcoordU];
            worstAffineError = std::max(worstAffineError, std::abs(affine - expected));
            ++checked;
        }
    }
    EXPECT_GT(checked, 300);
    // The test can tell the difference: screen-affine interpolation is far off here.
    EXPECT_GT(worstAffineError, 0.05);
}

TEST(PerspectiveCorrect, DepthIsScreenLinearNdcZ) {
    Fixture f;
    Mat4d projection = perspective(kFovY, 1.0, 0.5, 50.0);
    for (int y = 8; y < kSize; y += 8) {
        for (int x = 8; x < kSize; x += 8) {
            FixedPoint2 centre = samplePosition(x, y, 0, 0);
            if (!coversPoint(f.setup, centre)) continue;
            // Eye-space point on the plane along this pixel's ray, projected and mapped to [0, 1].
            double t = std::tan(kFovY / 2);
            Vec3d ray{((x + 0.5) / kSize * 2 - 1) * t, (1 - (y + 0.5) / kSize * 2) * t, -1};
            Vec3d sol = solve(f.eye[1] - f.eye[0], f.eye[2] - f.eye[0], -ray, -f.eye[0]);
            Vec4d clip = projection * Vec4d(ray * sol.z, 1.0);
            double expected = clip.z / clip.w * 0.5 + 0.5;
            // Depth changes by about 2e-3 per pixel across this triangle, and snapping moves
            // each vertex by up to 1/512 pixel per axis: errors up to ~4e-6 are the snap,
            // not the interpolation.
            EXPECT_NEAR(interpolateDepth(f.setup, barycentricAt(f.setup, centre)), expected, 1e-5);
        }
    }
}
