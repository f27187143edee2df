// The line and point rules of the back-end contract (raster_backend.hpp; the boundary choices
// are line_point_rasterizer.cpp's, made to match llvmpipe), on hand-worked cases, run against
// every back end: one-pixel-wide lines take, for each pixel centre crossed along the major
// axis (half-open at the end point), the pixel whose centre is nearest the line along the
// minor axis; a point of size 1 takes the pixel that contains it; a line or point fragment
// covers every sample of its pixel, is depth-tested LESS and merged in submission order.
#include <gtest/gtest.h>

#include <set>

#include "backend_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::test;

namespace {

class BackendLinesPoints : public ::testing::TestWithParam<RasterBackendKind> {
protected:
    std::unique_ptr<RasterBackend> backend_ = makeRasterBackend(GetParam());
};

using PixelSet = std::set<std::pair<int, int>>;

ScreenLine lineOf(Vec2d a, Vec2d b, double depth = 0.5, Vec4f colorA = {1, 1, 1, 1}, Vec4f colorB = {1, 1, 1, 1}) {
    return {{colouredVertex(a, depth, colorA), colouredVertex(b, depth, colorB)}};
}

// The pixels a single draw wrote to (every sample of each must be written: colour 1).
PixelSet writtenPixels(const Framebuffer& fb) {
    PixelSet pixels;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            int written = 0;
            for (int s = 0; s < fb.samplesPerPixel(); ++s) written += fb.color(x, y, s).x == 1.0f;
            if (written == 0) continue;
            EXPECT_EQ(written, fb.samplesPerPixel()) << "a line or point fragment covers every sample of its pixel";
            pixels.insert({x, y});
        }
    return pixels;
}

}  // namespace

RASTERPIPE_INSTANTIATE_FOR_BOTH_BACKENDS(BackendLinesPoints);

TEST_P(BackendLinesPoints, LinesTakeTheNearestPixelAlongTheMinorAxis) {
    struct Case {
        const char* what;
        Vec2d a, b;
        PixelSet expected;
    };
    const Case cases[] = {
        // x-major, slope 3/8: centres x = 0.5 … 7.5; y = 2.3125 + 3/8 · k → rows 2 2 3 3 3 4 4 4.
        {"x-major", {0.5, 2.3125}, {8.5, 5.3125}, {{0, 2}, {1, 2}, {2, 3}, {3, 3}, {4, 3}, {5, 4}, {6, 4}, {7, 4}}},
        // y-major, slope 3/8: centres y = 0.5 … 7.5; x = 3.3125 + 3/8 · k → columns 3 3 4 4 4 5 5 5.
        {"y-major", {3.3125, 0.5}, {6.3125, 8.5}, {{3, 0}, {3, 1}, {4, 2}, {4, 3}, {4, 4}, {5, 5}, {5, 6}, {5, 7}}},
        // Horizontal from x = 2 to 10 at y = 5.5: centres 2.5 … 9.5 (10.5 is past the end).
        {"horizontal", {2, 5.5}, {10, 5.5}, {{2, 5}, {3, 5}, {4, 5}, {5, 5}, {6, 5}, {7, 5}, {8, 5}, {9, 5}}},
        // Half-open: it ends exactly on the centre of pixel 6, which it does not take; it
        // starts exactly on the centre of pixel 2, which it does.
        {"ends on a centre", {2.5, 3.25}, {6.5, 3.25}, {{2, 3}, {3, 3}, {4, 3}, {5, 3}}},
        // Vertical, across the tile boundary at y = 64.
        {"vertical", {70.75, 61}, {70.75, 67}, {{70, 61}, {70, 62}, {70, 63}, {70, 64}, {70, 65}, {70, 66}}},
        // Shorter than a pixel and crossing no centre along the major axis: nothing.
        {"no centre crossed", {4.6, 7.2}, {5.4, 7.3}, {}},
    };
    for (int samples : {1, 4}) {
        for (const Case& c : cases) {
            RecordingShader shader;
            Framebuffer fb = clearedFramebuffer(96, 80, samples, {0, 0, 0, 1});
            ScreenLine line = lineOf(c.a, c.b);
            RasterStatistics stats = backend_->drawLines({&line, 1}, drawStateFor(shader, BlendMode::Replace, false, false), fb);
            EXPECT_EQ(writtenPixels(fb), c.expected) << c.what << ", " << samples << " samples";
            EXPECT_EQ(stats.fragmentsShaded, c.expected.size()) << c.what;
            EXPECT_EQ(stats.samplesCovered, c.expected.size() * static_cast<std::size_t>(samples)) << c.what;
            EXPECT_EQ(stats.samplesPassedDepth, c.expected.size() * static_cast<std::size_t>(samples)) << c.what;
            EXPECT_EQ(stats.trianglesRasterized, 0u);
        }
    }
}

// Colour along a line is perspective-correct; with 1/w = 1 at both ends it is linear in the
// major axis: from 0 at x = 0.5 to 1 at x = 8.5, pixel k reads k / 8 (exact in float).
TEST_P(BackendLinesPoints, LineVaryingsFollowTheLine) {
    RecordingShader shader;
    Framebuffer fb = clearedFramebuffer(16, 8, 1, {0, 0, 0, 1});
    ScreenLine line = lineOf({0.5, 3.5}, {8.5, 3.5}, 0.5, {0, 0, 0, 1}, {1, 0.5f, 0.25f, 1});
    backend_->drawLines({&line, 1}, drawStateFor(shader, BlendMode::Replace, false, false), fb);
    for (int k = 0; k < 8; ++k) {
        const Vec4f c = fb.color(k, 3, 0);
        EXPECT_EQ(c.x, k / 8.0f) << "pixel " << k;
        EXPECT_EQ(c.y, k / 16.0f) << "pixel " << k;
        EXPECT_EQ(c.z, k / 32.0f) << "pixel " << k;
    }
}

TEST_P(BackendLinesPoints, LinesAreDepthTestedAndMergedInOrder) {
    RecordingShader shader;
    Framebuffer fb = clearedFramebuffer(32, 16, 2, {0, 0, 0, 1});
    // Three lines over the same eight pixels of row 5: red at 0.5, green at 0.5 (a tie: LESS
    // keeps red), blue at 0.25 (nearer: wins) but only over x = 6 … 9.
    std::vector<ScreenLine> lines{lineOf({2, 5.5}, {10, 5.5}, 0.5, {1, 0, 0, 1}, {1, 0, 0, 1}),
                                  lineOf({2, 5.5}, {10, 5.5}, 0.5, {0, 1, 0, 1}, {0, 1, 0, 1}),
                                  lineOf({6, 5.5}, {10, 5.5}, 0.25, {0, 0, 1, 1}, {0, 0, 1, 1})};
    RasterStatistics stats = backend_->drawLines(lines, drawStateFor(shader), fb);
    for (int x = 2; x < 10; ++x)
        for (int s = 0; s < 2; ++s) {
            const Vec4f c = fb.color(x, 5, s);
            EXPECT_EQ(c.x, x < 6 ? 1.0f : 0.0f) << x;
            EXPECT_EQ(c.z, x < 6 ? 0.0f : 1.0f) << x;
            EXPECT_EQ(c.y, 0.0f) << x << ": the second of two lines at equal depth was drawn";
            EXPECT_EQ(fb.depth(x, 5, s), x < 6 ? 0.5f : 0.25f);
        }
    EXPECT_EQ(stats.samplesCovered, (8u + 8 + 4) * 2);
    EXPECT_EQ(stats.fragmentsShaded, 8u + 4);  // the tied green line is not shaded (early depth)
    EXPECT_EQ(stats.fragmentsDepthRejected, 8u);
    EXPECT_EQ(stats.samplesPassedDepth, (8u + 4) * 2);
}

TEST_P(BackendLinesPoints, PointsTakeThePixelThatContainsThem) {
    struct Case {
        Vec2d position;
        std::pair<int, int> pixel;
    };
    const Case cases[] = {
        {{3.25, 4.75}, {3, 4}},
        {{63.9375, 64.0625}, {63, 64}},  // either side of a tile corner
        {{64.0625, 63.9375}, {64, 63}},
        // On pixel boundaries the pixel of smaller GL window coordinate (line_point_rasterizer.cpp,
        // as llvmpipe): column ⌈x⌉ − 1, and row ⌊y⌋ (the lower of the two on screen).
        {{5.0, 6.0}, {4, 6}},
    };
    for (const Case& c : cases) {
        RecordingShader shader;
        Framebuffer fb = clearedFramebuffer(96, 80, 4, {0, 0, 0, 1});
        ScreenVertex point = colouredVertex(c.position, 0.5, {1, 1, 1, 1});
        RasterStatistics stats = backend_->drawPoints({&point, 1}, drawStateFor(shader, BlendMode::Replace, false, false), fb);
        EXPECT_EQ(writtenPixels(fb), (PixelSet{c.pixel})) << c.position.x << "," << c.position.y;
        EXPECT_EQ(stats.fragmentsShaded, 1u);
        EXPECT_EQ(stats.samplesCovered, 4u);
    }
}

TEST_P(BackendLinesPoints, PointsAreDepthTestedAndMergedInOrder) {
    RecordingShader shader;
    Framebuffer fb = clearedFramebuffer(16, 16, 1, {0, 0, 0, 1});
    std::vector<ScreenVertex> points{colouredVertex({7.5, 7.5}, 0.5, {1, 0, 0, 1}),
                                     colouredVertex({7.25, 7.75}, 0.5, {0, 1, 0, 1}),   // tie: stays red
                                     colouredVertex({9.5, 7.5}, 1.0, {0, 1, 0, 1}),     // depth 1: never passes
                                     colouredVertex({3.5, 2.5}, 0.75, {0, 0, 1, 1}),
                                     colouredVertex({3.5, 2.5}, 0.25, {1, 1, 0, 1})};   // nearer: wins
    RasterStatistics stats = backend_->drawPoints(points, drawStateFor(shader), fb);
    EXPECT_EQ(fb.color(7, 7, 0).x, 1.0f);
    EXPECT_EQ(fb.color(7, 7, 0).y, 0.0f);
    EXPECT_EQ(fb.color(9, 7, 0).y, 0.0f);
    EXPECT_EQ(fb.depth(9, 7, 0), 1.0f);
    EXPECT_EQ(fb.color(3, 2, 0).x, 1.0f);
    EXPECT_EQ(fb.color(3, 2, 0).y, 1.0f);
    EXPECT_EQ(fb.depth(3, 2, 0), 0.25f);
    EXPECT_EQ(stats.samplesCovered, 5u);
    EXPECT_EQ(stats.samplesPassedDepth, 3u);
    EXPECT_EQ(stats.fragmentsShaded, 3u);
    EXPECT_EQ(stats.fragmentsDepthRejected, 2u);  // the tie and the point at depth 1
}
