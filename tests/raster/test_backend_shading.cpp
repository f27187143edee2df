// The shading clauses of the back-end contract, run against every back end: each pixel is
// shaded at most once per triangle, and only where some covered sample passed the depth test
// (early depth); the statistics count what happened; and the batched shader interface
// (fragment_shader.hpp, fragment_batch.hpp, fragment_quad.hpp): live lanes are exactly the
// covered-and-passed pixels, quads sit on GL's 2 × 2 grid counted from the bottom-left corner,
// helper lanes carry extrapolated varyings, every lane's varyings and texture derivatives are
// those fragment_quad.hpp defines for its pixel and quad, one derivative pair per quad under
// the PerQuad and Llvmpipe rules.
#include <gtest/gtest.h>

#include <bit>
#include <set>

#include <rasterpipe/raster/fragment_quad.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

#include "backend_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::test;

namespace {

class BackendShading : public ::testing::TestWithParam<RasterBackendKind> {
protected:
    std::unique_ptr<RasterBackend> backend_ = makeRasterBackend(GetParam());
};

std::vector<ScreenTriangle> rectangle(double x0, double y0, double x1, double y1, double depth, Vec4f color,
                                      int firstId) {
    return {flatTriangle({x0, y0}, {x1, y0}, {x0, y1}, depth, color, firstId),
            flatTriangle({x1, y0}, {x1, y1}, {x0, y1}, depth, color, firstId + 1)};
}

bool sameBits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

}  // namespace

RASTERPIPE_INSTANTIATE_FOR_BOTH_BACKENDS(BackendShading);

// An occluder covers columns 0 … 63 at depth 0.25; a rectangle over the whole 160 × 120 target
// at depth 0.5 follows, discarding columns x ≡ 0 (mod 5). Counted by hand, 1 sample (each
// pixel centre belongs to one of a rectangle's two triangles): covered 160·120; depth-rejected
// behind the occluder, 64·120; shaded only right of it, 96·120; discarded 19 columns (65, 70,
// … 155) · 120; passed (96 − 19)·120. Then with 4 samples and more triangles, against the model.
TEST_P(BackendShading, EarlyDepthAndStatisticsCountedByHand) {
    Framebuffer fb = clearedFramebuffer(160, 120, 1, {0, 0, 0, 1});
    RecordingShader occluderShader;
    DrawState state;
    state.shader = &occluderShader;
    const std::vector<ScreenTriangle> occluder = rectangle(0, 0, 64, 120, 0.25, {1, 0, 0, 1}, 0);
    expectSameStatistics(backend_->drawTriangles(occluder, state, fb),
                         {.trianglesRasterized = 2, .fragmentsShaded = 64 * 120, .fragmentsDiscarded = 0,
                          .fragmentsDepthRejected = 0, .samplesCovered = 64 * 120, .samplesPassedDepth = 64 * 120,
                          .times = {}});

    DiscardRule everyFifthColumn = [](int, int x, int) { return x % 5 == 0; };
    RecordingShader shader(everyFifthColumn);
    state.shader = &shader;
    const std::vector<ScreenTriangle> behind = rectangle(0, 0, 160, 120, 0.5, {0, 1, 0, 1}, 2);
    expectSameStatistics(backend_->drawTriangles(behind, state, fb),
                         {.trianglesRasterized = 2, .fragmentsShaded = 96 * 120, .fragmentsDiscarded = 19 * 120,
                          .fragmentsDepthRejected = 64 * 120, .samplesCovered = 160 * 120,
                          .samplesPassedDepth = (96 - 19) * 120, .times = {}});
    for (const auto& [key, count] : shader.liveLanes()) {
        EXPECT_GE(std::get<1>(key), 64) << "shaded behind the occluder: early depth must skip it";
        EXPECT_EQ(count, 1);
    }
    EXPECT_EQ(shader.liveLanes().size(), 96u * 120);

    Framebuffer msaa = clearedFramebuffer(160, 120, 4, {0, 0, 0, 1});
    state.shader = &occluderShader;
    backend_->drawTriangles(occluder, state, msaa);
    shader.clear();
    state.shader = &shader;
    std::vector<ScreenTriangle> mixed = behind;
    mixed.push_back(flatTriangle({30, 10}, {150, 60}, {40, 110}, 0.125, {0, 0, 1, 1}, 4));  // in front of both
    mixed.push_back(flatTriangle({10, 100}, {100, 5}, {120, 115}, 0.375, {1, 1, 0, 1}, 5));
    expectDrawMatchesModel(*backend_, mixed, state, shader, msaa, everyFifthColumn);
}

// Overlapping triangles in one call: each shades each of its pixels once, however many
// triangles cover it (live lanes are counted per triangle).
TEST_P(BackendShading, EachPixelIsShadedOncePerTriangle) {
    std::vector<ScreenTriangle> stack;
    for (int k = 0; k < 24; ++k)
        stack.push_back(flatTriangle({2.0 + k, 3}, {150, 8.0 + 2 * k}, {20.0 + 3 * k, 117}, 0.5, {1, 1, 1, 1}, k));
    for (int samples : {1, 8}) {
        RecordingShader shader;
        DrawState state;
        state.shader = &shader;
        state.depthTest = false;
        Framebuffer fb = clearedFramebuffer(160, 120, samples, {0, 0, 0, 1});
        expectDrawMatchesModel(*backend_, stack, state, shader, fb);
    }
}

namespace {

// A triangle whose texture coordinates are its screen position (u = x, v = y), with 1/w = 1 at
// every vertex, so that perspective-correct interpolation is affine and any lane, inside or
// outside the triangle, must read its own pixel centre.
ScreenTriangle screenPositionTriangle(Vec2d a, Vec2d b, Vec2d c, int id) {
    ScreenTriangle t = flatTriangle(a, b, c, 0.5, {1, 1, 1, 1}, id);
    for (ScreenVertex& v : t.vertices) {
        v.varyings.setTexcoord(Vec2f(v.position));
        v.varyings.setTexcoord1(Vec2f(v.position) * 0.5f);
    }
    return t;
}

// A perspective triangle: 1/w differs per vertex, so derivatives differ from pixel to pixel.
ScreenTriangle perspectiveTriangle(std::array<Vec2d, 3> positions, int id, bool frontFacing) {
    ScreenTriangle t = flatTriangle(positions[0], positions[1], positions[2], 0.5, {1, 1, 1, 1}, id);
    const double inverseW[3] = {1.0, 0.25, 0.6};
    const Vec2f uv[3] = {{0, 0}, {4, 0.5f}, {1, 3}};
    for (int i = 0; i < 3; ++i) {
        ScreenVertex& v = t.vertices[static_cast<std::size_t>(i)];
        v.inverseW = inverseW[i];
        v.varyings.setTexcoord(uv[i]);
        v.varyings.setTexcoord1(uv[i] * 8.0f);
        v.varyings.setNormal({0.5f * i, 1, 0});
        v.varyings.setEyePosition({1, 2.0f * i, -3});
    }
    t.frontFacing = frontFacing;
    t.faceNormal.y = frontFacing ? 1.0f : -1.0f;
    return t;
}

// Triangles 0 and 1 have u = x, v = y; 2 and 3 are perspective, 3 back-facing. On the 1/16
// grid (for the model) or off it (vertices anywhere, so that attribute arithmetic rounds).
std::vector<ScreenTriangle> batchTriangles(int height, bool onGrid) {
    const double h = height;
    if (onGrid)
        return {screenPositionTriangle({2, 1}, {139, 7}, {11, h}, 0),
                screenPositionTriangle({70.5, 30.25}, {75.0625, 33}, {69, 36.5}, 1),  // a few pixels
                perspectiveTriangle({{{3, 60}, {137, 2}, {90, 69}}}, 2, true),
                perspectiveTriangle({{{3, 60}, {137, 2}, {90, 69}}}, 3, false)};
    return {screenPositionTriangle({2.3, 1.7}, {138.61, 7.13}, {10.9, h - 0.21}, 0),
            screenPositionTriangle({70.43, 30.29}, {75.1, 33.07}, {69.02, 36.61}, 1),
            perspectiveTriangle({{{3.31, 60.77}, {136.93, 2.21}, {90.17, 68.89}}}, 2, true),
            perspectiveTriangle({{{3.31, 60.77}, {136.93, 2.21}, {90.17, 68.89}}}, 3, false)};
}

constexpr TextureLodRule kRules[] = {TextureLodRule::PerPixel, TextureLodRule::PerQuad, TextureLodRule::Llvmpipe};

// Every batch a shader saw for `triangles` (ids = indices) drawn into a width × height target.
void expectBatchesKeepTheContract(const RecordingShader& shader, const std::vector<ScreenTriangle>& triangles,
                                  TextureLodRule rule, int width, int height) {
    int failures = 0;
    auto fail = [&]() -> bool { return ++failures <= 12; };
    for (const FragmentBatch& batch : shader.batches()) {
        const int id = triangleIdOf(batch);
        ASSERT_TRUE(id >= 0 && id < static_cast<int>(triangles.size()));
        const ScreenTriangle& triangle = triangles[static_cast<std::size_t>(id)];
        const TriangleSetup setup = setupTriangle(triangle);
        ASSERT_GE(batch.quadCount, 1);
        ASSERT_LE(batch.quadCount, kMaxBatchQuads);
        EXPECT_EQ(batch.liveMask >> batch.laneCount(), 0u) << "live bits beyond the batch's lanes";
        EXPECT_EQ(batch.textureLod, rule);
        EXPECT_EQ(batch.frontFacing, triangle.frontFacing);
        EXPECT_EQ(batch.faceNormal, triangle.faceNormal);
        EXPECT_EQ(batch.varyingMask & shader.varyingsRead(), shader.varyingsRead())
            << "a slot the shader reads was not interpolated";
        std::set<std::pair<int, int>> quads;
        for (int q = 0; q < batch.quadCount; ++q) {
            const int qx = batch.quadX[static_cast<std::size_t>(q)], qy = batch.quadY[static_cast<std::size_t>(q)];
            EXPECT_TRUE(quads.insert({qx, qy}).second) << "quad " << qx << "," << qy << " twice in a batch";
            if ((qx % 2 != 0 || (height - 1 - qy) % 2 != 0) && fail())
                ADD_FAILURE() << "quad lane 0 at " << qx << "," << qy << ": not an even GL column and row";
        }
        for (int lane = 0; lane < batch.laneCount(); ++lane) {
            const int x = batch.laneX(lane), y = batch.laneY(lane);
            if (batch.isLive(lane) && (x < 0 || y < 0 || x >= width || y >= height) && fail())
                ADD_FAILURE() << "live lane outside the target at " << x << "," << y;
            // Every lane, live or helper: the one definition of fragment_quad.hpp, and the
            // varyings as triangle_setup.hpp interpolates them at the pixel centre.
            const FragmentInput expected = fragmentInputAt(setup, triangle, x, y, rule, height);
            const Varyings interpolated = interpolateVaryings(setup, attributeBarycentricsAt(setup, {x + 0.5, y + 0.5}));
            const FragmentInput actual = batch.laneInput(lane);
            for (int slot = 0; slot < kVaryingCount; ++slot) {
                if (!((batch.varyingMask >> slot) & 1u)) continue;
                const float got = actual.varyings.values[static_cast<std::size_t>(slot)];
                const float want = expected.varyings.values[static_cast<std::size_t>(slot)];
                const float formula = interpolated.values[static_cast<std::size_t>(slot)];
                if ((!sameBits(got, want) || !sameBits(got, formula)) && fail())
                    ADD_FAILURE() << "triangle " << id << " lane " << lane << " (" << x << "," << y
                                  << (batch.isLive(lane) ? ", live" : ", helper") << ") slot " << slot << ": " << got
                                  << ", fragment_quad.hpp gives " << want << ", interpolateVaryings " << formula;
            }
            const Vec2f got[4] = {actual.texcoordDx, actual.texcoordDy, actual.texcoord1Dx, actual.texcoord1Dy};
            const Vec2f want[4] = {expected.texcoordDx, expected.texcoordDy, expected.texcoord1Dx, expected.texcoord1Dy};
            for (int d = 0; d < 4; ++d)
                if ((!sameBits(got[d].x, want[d].x) || !sameBits(got[d].y, want[d].y)) && fail())
                    ADD_FAILURE() << "triangle " << id << " lane " << lane << " (" << x << "," << y
                                  << "): texture derivative " << d << " differs from fragment_quad.hpp's";
            // Helper lanes are extrapolated, not copies: u = x and v = y at the pixel centre.
            // Tolerance 1e-4: float rounding of values below 140 (ulp 1.5e-5).
            if (id <= 1 && ((std::abs(actual.varyings.texcoord().x - (x + 0.5f)) > 1e-4f ||
                             std::abs(actual.varyings.texcoord().y - (y + 0.5f)) > 1e-4f)) && fail())
                ADD_FAILURE() << "lane at " << x << "," << y << " reads u, v = " << actual.varyings.texcoord().x << ", "
                              << actual.varyings.texcoord().y << ", not its pixel centre";
        }
        if (rule == TextureLodRule::PerPixel) continue;
        // PerQuad and Llvmpipe: one pair per quad, the coarse differences of lane 0 to its
        // right (lane 1) and upper (lane 2) neighbours, per step down the image.
        for (int q = 0; q < batch.quadCount; ++q)
            for (int d = 0; d < kTexcoordDerivativeCount; ++d)
                for (int lane = 4 * q + 1; lane < 4 * q + 4; ++lane)
                    if (!sameBits(batch.texcoordDerivatives[d][lane], batch.texcoordDerivatives[d][4 * q]) && fail())
                        ADD_FAILURE() << "derivative " << d << " differs within quad " << q << " (lane " << lane << ")";
        const float* u = batch.varyings[kVaryingTexcoordU];
        const float* v = batch.varyings[kVaryingTexcoordV];
        for (int q = 0; q < batch.quadCount; ++q) {
            const int l0 = 4 * q;
            EXPECT_TRUE(sameBits(batch.texcoordDerivatives[kTexcoord0DuDx][l0], u[l0 + 1] - u[l0]));
            EXPECT_TRUE(sameBits(batch.texcoordDerivatives[kTexcoord0DvDx][l0], v[l0 + 1] - v[l0]));
            EXPECT_TRUE(sameBits(batch.texcoordDerivatives[kTexcoord0DuDy][l0], -(u[l0 + 2] - u[l0])));
            EXPECT_TRUE(sameBits(batch.texcoordDerivatives[kTexcoord0DvDy][l0], -(v[l0 + 2] - v[l0])));
            if (id <= 1) {  // u = x, v = y: ∂u/∂x = 1, ∂v/∂y = 1 (down the image), the others 0
                EXPECT_NEAR(batch.texcoordDerivatives[kTexcoord0DuDx][l0], 1.0f, 1e-4f);
                EXPECT_NEAR(batch.texcoordDerivatives[kTexcoord0DvDy][l0], 1.0f, 1e-4f);
                EXPECT_NEAR(batch.texcoordDerivatives[kTexcoord0DvDx][l0], 0.0f, 1e-4f);
                EXPECT_NEAR(batch.texcoordDerivatives[kTexcoord0DuDy][l0], 0.0f, 1e-4f);
            }
        }
    }
}

}  // namespace

// The batch contract on an odd and an even framebuffer height (GL row g is image row
// height − 1 − g, so quads pair different image rows in the two), for each LOD rule; on the
// sample grid, where the model also says which pixels must be live, and off it.
TEST_P(BackendShading, BatchesFollowTheQuadContract) {
    constexpr int kTargetWidth = 140;
    for (int height : {71, 70}) {
        for (bool onGrid : {true, false}) {
            const std::vector<ScreenTriangle> triangles = batchTriangles(height, onGrid);
            for (TextureLodRule rule : kRules) {
                SCOPED_TRACE(::testing::Message() << "height " << height << ", rule " << textureLodRuleName(rule)
                                                  << (onGrid ? ", on the grid" : ", off the grid"));
                RecordingShader shader({}, true);
                DrawState state = drawStateFor(shader, BlendMode::Replace, false, false);
                state.textureLod = rule;
                Framebuffer fb = clearedFramebuffer(kTargetWidth, height, 4, {0, 0, 0, 1});
                if (onGrid) {
                    expectDrawMatchesModel(*backend_, triangles, state, shader, fb);  // live lanes = covered pixels
                } else {
                    backend_->drawTriangles(triangles, state, fb);
                }
                expectBatchesKeepTheContract(shader, triangles, rule, kTargetWidth, height);
            }
        }
    }
}
