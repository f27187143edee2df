// The merge clauses of the back-end contract (raster_backend.hpp, output_merger.hpp), run
// against every back end: primitives merged in submission order, the LESS depth test against
// a buffer cleared to 1, depthTest and depthWrite off, Replace and straight-alpha "over",
// discard, per-sample depth. Every expected value is worked by hand or by the model of
// backend_test_support.hpp, never read back from a back end.
//
// The target is 160 × 120, wider and taller than a 64 × 64 tile, and the triangles cross
// tile boundaries, so that a tiled back end merges each of them in several tiles.
#include <gtest/gtest.h>

#include "backend_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::test;

namespace {

constexpr int kWidth = 160, kHeight = 120;
const Vec4f kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1}, kBlue{0, 0, 1, 1};

class BackendMerge : public ::testing::TestWithParam<RasterBackendKind> {
protected:
    std::unique_ptr<RasterBackend> backend_ = makeRasterBackend(GetParam());
};

// Two triangles that overlap around the probe pixel (80, 60), each over several tiles.
ScreenTriangle firstOverlapping(double depth, Vec4f color, int id = 0) {
    return flatTriangle({4, 4}, {150, 10}, {20, 116}, depth, color, id);
}
ScreenTriangle secondOverlapping(double depth, Vec4f color, int id = 1) {
    return flatTriangle({156, 20}, {140, 116}, {8, 60}, depth, color, id);
}
constexpr int kProbeX = 80, kProbeY = 60;

std::array<GridPoint, 3> gridOf(const ScreenTriangle& t) {
    return {toGrid(t.vertices[0].position), toGrid(t.vertices[1].position), toGrid(t.vertices[2].position)};
}

bool coversPixelCentre(const ScreenTriangle& t, int x, int y) {
    return topLeftRuleCovers(gridOf(t), samplePoint(x, y, SampleOffset{0, 0}));
}

void expectColour(const Framebuffer& fb, int x, int y, int sample, Vec4f expected) {
    const Vec4f c = fb.color(x, y, sample);
    EXPECT_EQ(c.x, expected.x) << "pixel " << x << "," << y << " sample " << sample;
    EXPECT_EQ(c.y, expected.y) << "pixel " << x << "," << y << " sample " << sample;
    EXPECT_EQ(c.z, expected.z) << "pixel " << x << "," << y << " sample " << sample;
    EXPECT_EQ(c.w, expected.w) << "pixel " << x << "," << y << " sample " << sample;
}

}  // namespace

RASTERPIPE_INSTANTIATE_FOR_BOTH_BACKENDS(BackendMerge);

// Submission order, with blending: src-over is not commutative, so the order shows. Every
// value is a short binary fraction, exact in float whatever the evaluation order or fused
// multiply-adds: the test is about order, not rounding.
TEST_P(BackendMerge, TranslucentTrianglesBlendInSubmissionOrder) {
    const Vec4f grey{0.5f, 0.5f, 0.5f, 1}, halfRed{1, 0, 0, 0.5f}, quarterBlue{0, 0, 1, 0.25f};
    ASSERT_TRUE(coversPixelCentre(firstOverlapping(0.5, halfRed), kProbeX, kProbeY));
    ASSERT_TRUE(coversPixelCentre(secondOverlapping(0.5, quarterBlue), kProbeX, kProbeY));
    // Worked by hand: red at 1/2 over grey = (0.75, 0.25, 0.25, 1); blue at 1/4 over that
    // = (0.5625, 0.1875, 0.4375, 1). Blue first: (0.375, 0.375, 0.625, 1), then red:
    // (0.6875, 0.1875, 0.3125, 1).
    struct Case {
        std::vector<ScreenTriangle> triangles;
        Vec4f expected;
    };
    const Case cases[] = {
        {{firstOverlapping(0.5, halfRed), secondOverlapping(0.25, quarterBlue)}, {0.5625f, 0.1875f, 0.4375f, 1}},
        {{secondOverlapping(0.25, quarterBlue), firstOverlapping(0.5, halfRed)}, {0.6875f, 0.1875f, 0.3125f, 1}},
    };
    for (const Case& c : cases) {
        RecordingShader shader;
        DrawState state = drawStateFor(shader, BlendMode::AlphaOver, true, false);  // as glTF BLEND draws
        Framebuffer fb = clearedFramebuffer(kWidth, kHeight, 1, grey);
        expectDrawMatchesModel(*backend_, c.triangles, state, shader, fb);  // one call
        expectColour(fb, kProbeX, kProbeY, 0, c.expected);
        // The same in two calls: order across calls, too.
        Framebuffer twoCalls = clearedFramebuffer(kWidth, kHeight, 1, grey);
        for (const ScreenTriangle& t : c.triangles) backend_->drawTriangles({&t, 1}, state, twoCalls);
        expectColour(twoCalls, kProbeX, kProbeY, 0, c.expected);
        EXPECT_TRUE(framebuffersEqual(twoCalls, fb));
    }
}

// LESS, not LEQUAL: of two coplanar triangles drawn in turn, the FIRST stays. The depth varies
// across the triangle, so the tie holds for interpolated depths (the same vertices give the
// same values), at every sample of 1 and of 4.
TEST_P(BackendMerge, CoplanarTrianglesKeepTheFirstDrawn) {
    auto sloped = [](Vec4f color, int id) {
        ScreenTriangle t = flatTriangle({3, 5}, {157, 9}, {31, 117}, 0.2, color, id);
        t.vertices[1].depth = 0.5;
        t.vertices[2].depth = 0.8;
        return t;
    };
    for (int samples : {1, 4}) {
        for (bool oneCall : {true, false}) {
            RecordingShader shader;
            DrawState state = drawStateFor(shader);
            Framebuffer fb = clearedFramebuffer(kWidth, kHeight, samples, {0, 0, 0, 1});
            std::vector<ScreenTriangle> pair{sloped(kRed, 0), sloped(kGreen, 1)};
            if (oneCall) {
                backend_->drawTriangles(pair, state, fb);
            } else {
                for (const ScreenTriangle& t : pair) backend_->drawTriangles({&t, 1}, state, fb);
            }
            int covered = 0;
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x)
                    for (int s = 0; s < samples; ++s) {
                        if (fb.depth(x, y, s) == 1.0f) continue;  // not covered
                        ++covered;
                        if (fb.color(x, y, s).x != 1.0f || fb.color(x, y, s).y != 0.0f) {
                            ADD_FAILURE() << "samples " << samples << (oneCall ? ", one call" : ", two calls")
                                          << ": pixel " << x << "," << y << " sample " << s
                                          << " shows the second of two coplanar triangles (LEQUAL?)";
                            return;
                        }
                    }
            EXPECT_GT(covered, 8000 * samples);
            // Early depth: the second triangle is shaded nowhere.
            for (const auto& [key, count] : shader.liveLanes())
                EXPECT_NE(std::get<0>(key), 1) << "the second, hidden triangle was shaded";
        }
    }
}

TEST_P(BackendMerge, DepthExactlyOneNeverPassesOnAClearedBuffer) {
    RecordingShader shader;
    DrawState state = drawStateFor(shader);
    Framebuffer fb = clearedFramebuffer(kWidth, kHeight, 4, {0.25f, 0.5f, 0.75f, 1});
    const Framebuffer before = fb;
    std::vector<ScreenTriangle> farthest{flatTriangle({0, 0}, {160, 0}, {0, 120}, 1.0, kRed, 0),
                                         flatTriangle({160, 0}, {160, 120}, {0, 120}, 1.0, kRed, 1)};
    RasterStatistics stats = expectDrawMatchesModel(*backend_, farthest, state, shader, fb);
    EXPECT_TRUE(framebuffersEqual(fb, before));
    EXPECT_EQ(stats.samplesCovered, 4u * kWidth * kHeight);  // the two cover the target exactly once
    EXPECT_GE(stats.fragmentsDepthRejected, 1u * kWidth * kHeight);  // pixels on the diagonal twice
    EXPECT_EQ(stats.samplesPassedDepth, 0u);
    EXPECT_EQ(stats.fragmentsShaded, 0u);
    EXPECT_TRUE(shader.liveLanes().empty());
}

TEST_P(BackendMerge, NearerSurfaceWinsInEitherOrder) {
    for (bool nearFirst : {true, false}) {
        RecordingShader shader;
        DrawState state = drawStateFor(shader);
        Framebuffer fb = clearedFramebuffer(kWidth, kHeight, 4, {0, 0, 0, 1});
        ScreenTriangle nearer = firstOverlapping(0.25, kRed, 0), farther = secondOverlapping(0.75, kBlue, 1);
        std::vector<ScreenTriangle> ts = nearFirst ? std::vector{nearer, farther} : std::vector{farther, nearer};
        expectDrawMatchesModel(*backend_, ts, state, shader, fb);
        expectColour(fb, kProbeX, kProbeY, 0, kRed);
        EXPECT_EQ(fb.depth(kProbeX, kProbeY, 0), 0.25f);
    }
}

// depthTest = false: every covered sample is written, whatever the stored depth; depth is
// then written when depthWrite is on (output_merger.hpp: "when enabled"), kept when it is off.
TEST_P(BackendMerge, DepthTestOffWritesOverNearerSamples) {
    for (bool depthWrite : {true, false}) {
        RecordingShader shader;
        Framebuffer fb = clearedFramebuffer(kWidth, kHeight, 1, {0, 0, 0, 1});
        backend_->drawTriangles(std::vector{firstOverlapping(0.25, kRed, 0)}, drawStateFor(shader), fb);
        shader.clear();
        DrawState state = drawStateFor(shader, BlendMode::Replace, false, depthWrite);
        expectDrawMatchesModel(*backend_, {secondOverlapping(0.75, kBlue, 1)}, state, shader, fb);
        expectColour(fb, kProbeX, kProbeY, 0, kBlue);
        EXPECT_EQ(fb.depth(kProbeX, kProbeY, 0), depthWrite ? 0.75f : 0.25f);
    }
}

// depthWrite = false: the depth test runs, the buffer keeps its depth, so a farther triangle
// drawn afterwards still passes there.
TEST_P(BackendMerge, DepthWriteOffKeepsTheStoredDepth) {
    RecordingShader shader;
    Framebuffer fb = clearedFramebuffer(kWidth, kHeight, 1, {0, 0, 0, 1});
    expectDrawMatchesModel(*backend_, {firstOverlapping(0.25, kRed, 0)}, drawStateFor(shader, BlendMode::Replace, true, false),
                           shader, fb);
    expectColour(fb, kProbeX, kProbeY, 0, kRed);
    EXPECT_EQ(fb.depth(kProbeX, kProbeY, 0), 1.0f);
    shader.clear();
    expectDrawMatchesModel(*backend_, {secondOverlapping(0.75, kBlue, 1)}, drawStateFor(shader), shader, fb);
    expectColour(fb, kProbeX, kProbeY, 0, kBlue);
    EXPECT_EQ(fb.depth(kProbeX, kProbeY, 0), 0.75f);
}

// Replace stores the shader's colour as it is, alpha included; AlphaOver is straight-alpha
// "over": dst = src·a + dst·(1 − a), alpha = a + dst.a·(1 − a). Worked by hand for
// src (1, 0.5, 0, 0.75) over dst (0.25, 0.5, 1, 0.5): (0.8125, 0.5, 0.25, 0.875).
TEST_P(BackendMerge, ReplaceAndAlphaOverFormulas) {
    const Vec4f dst{0.25f, 0.5f, 1, 0.5f}, src{1, 0.5f, 0, 0.75f};
    for (BlendMode blend : {BlendMode::Replace, BlendMode::AlphaOver}) {
        RecordingShader shader;
        Framebuffer fb = clearedFramebuffer(kWidth, kHeight, 2, dst);
        expectDrawMatchesModel(*backend_, {firstOverlapping(0.5, src)}, drawStateFor(shader, blend), shader, fb);
        for (int s = 0; s < 2; ++s)
            expectColour(fb, kProbeX, kProbeY, s, blend == BlendMode::Replace ? src : Vec4f{0.8125f, 0.5f, 0.25f, 0.875f});
        expectColour(fb, 158, 118, 0, dst);  // outside the triangle
    }
}

// A discarded fragment writes no colour and no depth: a farther triangle drawn afterwards
// shows through exactly at the discarded pixels, and the statistics count them.
TEST_P(BackendMerge, DiscardWritesNeitherColourNorDepth) {
    DiscardRule everyThirdPixelOfTheFirst = [](int id, int x, int y) { return id == 0 && (x + y) % 3 == 0; };
    RecordingShader shader(everyThirdPixelOfTheFirst);
    Framebuffer fb = clearedFramebuffer(kWidth, kHeight, 4, {0, 0, 0, 1});
    std::vector<ScreenTriangle> ts{firstOverlapping(0.25, kRed, 0), secondOverlapping(0.5, kGreen, 1)};
    expectDrawMatchesModel(*backend_, ts, drawStateFor(shader), shader, fb, everyThirdPixelOfTheFirst);
    ASSERT_EQ((kProbeX + kProbeY) % 3, 2);
    expectColour(fb, kProbeX, kProbeY, 0, kRed);
    expectColour(fb, kProbeX + 1, kProbeY, 0, kGreen);  // discarded by the first, the second shows
    EXPECT_EQ(fb.depth(kProbeX + 1, kProbeY, 0), 0.5f);
}

// Depth is per sample, from the triangle's depth plane at the sample's position, not at the
// pixel centre: the depth here is (x + 2y) / 512 at the vertices, so (x + 2y) / 512 at every
// covered sample. Tolerance 1e-6: the depth is stored as a float (half an ulp below 0.5 is
// 3e-8) after interpolation in double; a pixel-centre depth would be off by up to 0.004.
TEST_P(BackendMerge, DepthIsInterpolatedAtEverySample) {
    auto plane = [](double x, double y) { return (x + 2 * y) / 512; };
    const Vec2d a{4, 4}, b{156, 8}, c{20, 116};
    ScreenTriangle t = flatTriangle(a, b, c, 0, kRed, 0);
    t.vertices[0].depth = plane(a.x, a.y);
    t.vertices[1].depth = plane(b.x, b.y);
    t.vertices[2].depth = plane(c.x, c.y);
    RecordingShader shader;
    Framebuffer fb = clearedFramebuffer(kWidth, kHeight, 4, {0, 0, 0, 1});
    backend_->drawTriangles({&t, 1}, drawStateFor(shader), fb);
    const auto pattern = samplePattern(4);
    int failures = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int s = 0; s < 4; ++s) {
                GridPoint p = samplePoint(x, y, pattern[static_cast<std::size_t>(s)]);
                double expected = topLeftRuleCovers(gridOf(t), p) ? plane(p.x / 16.0, p.y / 16.0) : 1.0;
                if (std::abs(fb.depth(x, y, s) - expected) > 1e-6 && ++failures <= 8)
                    ADD_FAILURE() << "pixel " << x << "," << y << " sample " << s << ": depth " << fb.depth(x, y, s)
                                  << ", expected " << expected;
            }
}
