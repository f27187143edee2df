// Perspective-correct interpolation against the analytic answer: intersect each pixel's
// view ray with the triangle's plane in eye space and interpolate there.
#include <gtest/gtest.h>

#include <cmath>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/raster/fragment_quad.hpp>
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
    ScreenTriangle triangle;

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
        triangle = pieces[0];
        setup = setupTriangle(triangle);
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

// The shader's attributes come from the vertices as projected, not as snapped to 1/256 pixel
// (triangle_setup.hpp): at float precision of the analytic answer, where the snapped
// barycentrics are off by the snap (up to 1/512 pixel times ∂u/∂x).
TEST(PerspectiveCorrect, ShaderInputFollowsTheUnsnappedVertices) {
    Fixture f;
    int checked = 0;
    double worstSnapped = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            FixedPoint2 centre = samplePosition(x, y, 0, 0);
            if (!coversPoint(f.setup, centre)) continue;
            double expected = f.analyticU(x, y);
            FragmentInput input = fragmentInputAt(f.setup, f.triangle, x, y, TextureLodRule::PerPixel, kSize);
            // u ≤ 1 in float: 6e-8 per rounding; 1e-6 leaves room for a few.
            EXPECT_NEAR(input.varyings.texcoord().x, expected, 1e-6) << "pixel " << x << "," << y;
            double snapped = interpolateVaryings(f.setup, barycentricAt(f.setup, centre)).values[kVaryingTexcoordU];
            worstSnapped = std::max(worstSnapped, std::abs(snapped - expected));
            ++checked;
        }
    }
    EXPECT_GT(checked, 300);
    EXPECT_GT(worstSnapped, 2e-6);  // the snapped barycentrics would fail the bound above
}

// PerPixel: forward differences from each pixel centre. PerQuad (and Llvmpipe): one pair of
// coarse differences for the whole 2×2 quad, from its lower-left pixel (GL's origin is the
// bottom-left corner; kSize is even, so quads are rows y, y + 1 for even y) to the right
// and upper neighbours, extrapolated outside the triangle (GLSL dFdxCoarse, dFdyCoarse).
TEST(PerspectiveCorrect, TextureDerivativesPerPixelAndPerQuad) {
    Fixture f;
    int quadsChecked = 0;
    double largestChangeWithinAQuad = 0;
    for (int y = 0; y < kSize; y += 2) {
        for (int x = 0; x < kSize; x += 2) {
            double quadDx = f.analyticU(x + 1, y + 1) - f.analyticU(x, y + 1);
            double quadDy = f.analyticU(x, y + 1) - f.analyticU(x, y);  // per row down
            bool any = false;
            for (int j = 0; j < 2; ++j) {
                for (int i = 0; i < 2; ++i) {
                    int px = x + i, py = y + j;
                    if (!coversPoint(f.setup, samplePosition(px, py, 0, 0))) continue;
                    any = true;
                    for (TextureLodRule rule : {TextureLodRule::PerQuad, TextureLodRule::Llvmpipe}) {
                        FragmentInput quad = fragmentInputAt(f.setup, f.triangle, px, py, rule, kSize);
                        EXPECT_EQ(quad.textureLod, rule);
                        EXPECT_NEAR(quad.texcoordDx.x, quadDx, 2e-6) << "pixel " << px << "," << py;
                        EXPECT_NEAR(quad.texcoordDy.x, quadDy, 2e-6) << "pixel " << px << "," << py;
                    }
                    FragmentInput pixel = fragmentInputAt(f.setup, f.triangle, px, py, TextureLodRule::PerPixel, kSize);
                    double pixelDx = f.analyticU(px + 1, py) - f.analyticU(px, py);
                    EXPECT_NEAR(pixel.texcoordDx.x, pixelDx, 2e-6) << "pixel " << px << "," << py;
                    EXPECT_NEAR(pixel.texcoordDy.x, f.analyticU(px, py + 1) - f.analyticU(px, py), 2e-6);
                    largestChangeWithinAQuad = std::max(largestChangeWithinAQuad, std::abs(pixelDx - quadDx));
                }
            }
            quadsChecked += any ? 1 : 0;
        }
    }
    EXPECT_GT(quadsChecked, 80);
    // The triangle recedes steeply: per-pixel derivatives do change within a quad.
    EXPECT_GT(largestChangeWithinAQuad, 1e-4);
}
