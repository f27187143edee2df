// The top-left fill rule: triangles that share edges cover every pixel centre exactly once.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <rasterpipe/raster/triangle_setup.hpp>

#include "raster_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::test;

namespace {

// Every pixel centre strictly inside `inside(x, y)` must be hit exactly once, every pixel
// centre strictly outside never.
template <typename Inside>
void expectCoveredOnce(const std::map<std::pair<int, int>, int>& hits, int width, int height, Inside inside) {
    for (const auto& [pixel, count] : hits) EXPECT_EQ(count, 1) << "pixel " << pixel.first << "," << pixel.second;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            int state = inside(x + 0.5, y + 0.5);  // 1 inside, 0 outside, −1 on the boundary
            auto it = hits.find({x, y});
            if (state == 1) {
                EXPECT_TRUE(it != hits.end()) << "crack at " << x << "," << y;
            }
            if (state == 0) {
                EXPECT_TRUE(it == hits.end()) << "hit outside at " << x << "," << y;
            }
        }
    }
}

}  // namespace

TEST(FillRule, TwoTrianglesOfASquareWithDiagonalThroughPixelCentres) {
    // The square [2.5, 10.5]² split along its diagonal: all four sides and the diagonal pass
    // exactly through pixel centres.
    Vec2d a{2.5, 2.5}, b{10.5, 2.5}, c{10.5, 10.5}, d{2.5, 10.5};
    auto hits = countHits({screenTriangle(a, b, c), screenTriangle(a, c, d)}, 16, 16);
    // Edges through centres: the square's own left and top edges include their centres
    // (top-left rule), its right and bottom edges exclude theirs.
    int expected = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            if (x + 0.5 >= 2.5 && x + 0.5 < 10.5 && y + 0.5 >= 2.5 && y + 0.5 < 10.5) {
                ++expected;
                EXPECT_EQ(hits.count({x, y}), 1u) << x << "," << y;
            }
    EXPECT_EQ(static_cast<int>(hits.size()), expected);
    for (const auto& [pixel, count] : hits) EXPECT_EQ(count, 1);
}

TEST(FillRule, WindingDoesNotChangeCoverage) {
    auto clockwise = countHits({screenTriangle({1.5, 1.5}, {9.5, 1.5}, {1.5, 9.5})}, 12, 12);
    auto counter = countHits({screenTriangle({1.5, 1.5}, {1.5, 9.5}, {9.5, 1.5})}, 12, 12);
    EXPECT_EQ(clockwise, counter);
    // Top edge y = 1.5 and left edge x = 1.5 are included; the hypotenuse x + y = 11 passes
    // through centres (k + 0.5, 10 − k + 0.5) and is a bottom-right edge: excluded.
    EXPECT_EQ(clockwise.count({1, 1}), 1u);
    EXPECT_EQ(clockwise.count({5, 5}), 0u);  // (5.5, 5.5): on the hypotenuse
    EXPECT_EQ(clockwise.count({4, 5}), 1u);
    EXPECT_EQ(clockwise.size(), 36u);        // 8 + 7 + … + 1 centres strictly inside or on top/left
}

TEST(FillRule, FanAroundAPixelCentreCoversEachPixelOnce) {
    // 12 triangles around a shared vertex that sits exactly on a pixel centre, with spokes
    // along pixel rows, columns and diagonals (edges exactly through centres).
    const Vec2d centre{16.5, 16.5};
    std::vector<ScreenTriangle> fan;
    const int spokes = 12;
    std::vector<Vec2d> rim;
    for (int i = 0; i < spokes; ++i) {
        double angle = 2 * std::numbers::pi * i / spokes;
        rim.push_back(centre + Vec2d{std::round(12 * std::cos(angle)), std::round(12 * std::sin(angle))});
    }
    for (int i = 0; i < spokes; ++i) fan.push_back(screenTriangle(centre, rim[i], rim[(i + 1) % spokes]));
    auto hits = countHits(fan, 34, 34);
    for (const auto& [pixel, count] : hits) EXPECT_EQ(count, 1) << pixel.first << "," << pixel.second;
    EXPECT_EQ(hits.count({16, 16}), 1u);  // the shared vertex's pixel belongs to exactly one
    // The fan's outline is a convex 12-gon; every centre well inside it is covered.
    for (int y = 12; y <= 20; ++y)
        for (int x = 12; x <= 20; ++x) EXPECT_EQ(hits.count({x, y}), 1u) << "crack at " << x << "," << y;
}

TEST(FillRule, TessellatedGridWithRandomInteriorVerticesHasNoCracksOrOverlaps) {
    // A 12 × 12 grid of quads whose interior vertices are jittered to arbitrary subpixel
    // positions, each quad split into two triangles along alternating diagonals.
    std::mt19937 random(20261214);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    const int n = 12;
    const double cell = 4.0;
    std::vector<std::vector<Vec2d>> grid(n + 1, std::vector<Vec2d>(n + 1));
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            bool border = i == 0 || j == 0 || i == n || j == n;
            grid[j][i] = Vec2d{2 + i * cell + (border ? 0 : jitter(random) * cell),
                               2 + j * cell + (border ? 0 : jitter(random) * cell)};
        }
    std::vector<ScreenTriangle> triangles;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            Vec2d a = grid[j][i], b = grid[j][i + 1], c = grid[j + 1][i + 1], d = grid[j + 1][i];
            if ((i + j) % 2 == 0) {
                triangles.push_back(screenTriangle(a, b, c));
                triangles.push_back(screenTriangle(a, c, d));
            } else {
                triangles.push_back(screenTriangle(a, b, d));
                triangles.push_back(screenTriangle(b, c, d));
            }
        }
    for (const ScreenTriangle& t : triangles) ASSERT_GT(setupTriangle(t).doubleArea, 0);  // none flipped
    auto hits = countHits(triangles, 56, 56);
    // The outer boundary is the square [2, 50]², on integer lines, never through centres.
    expectCoveredOnce(hits, 56, 56, [](double x, double y) { return x > 2 && x < 50 && y > 2 && y < 50 ? 1 : 0; });
    EXPECT_EQ(hits.size(), 48u * 48u);
}

TEST(FillRule, SubpixelTrianglesCoverOnlyTheCentresTheyContain) {
    // Entirely inside one pixel, not containing its centre: no hit.
    EXPECT_TRUE(countHits({screenTriangle({3.1, 3.1}, {3.4, 3.1}, {3.1, 3.4})}, 8, 8).empty());
    // Tiny, but around the centre of pixel (3, 3): exactly that pixel.
    auto around = countHits({screenTriangle({3.4, 3.4}, {3.7, 3.45}, {3.45, 3.7})}, 8, 8);
    ASSERT_EQ(around.size(), 1u);
    EXPECT_EQ(around.begin()->first, std::make_pair(3, 3));
    // Below the subpixel grid (all three vertices snap to the same point): degenerate, dropped.
    EXPECT_TRUE(countHits({screenTriangle({3.5, 3.5}, {3.5001, 3.5}, {3.5, 3.5001})}, 8, 8).empty());
    // A sliver: 0.05 px wide, 6 px tall, straddling the centres of column 2.
    auto sliver = countHits({screenTriangle({2.48, 1.0}, {2.53, 1.0}, {2.505, 7.0})}, 8, 8);
    for (const auto& [pixel, count] : sliver) EXPECT_EQ(pixel.first, 2);
    EXPECT_GE(sliver.size(), 4u);
}

TEST(FillRule, SnappingIsToEighthBitSubpixels) {
    EXPECT_EQ(kSubpixelBits, 8);
    FixedPoint2 p = snapToSubpixelGrid({1.0 + 1.0 / 512.0, 2.0});  // exactly half a step: rounds up
    EXPECT_EQ(p.x, 256 + 1);
    EXPECT_EQ(p.y, 512);
    FixedPoint2 q = snapToSubpixelGrid({1.0 + 1.0 / 1024.0, 0.0});  // a quarter step: rounds down
    EXPECT_EQ(q.x, 256);
}

TEST(FillRule, TopAndLeftEdgesAreClassified) {
    ScreenTriangle t = screenTriangle({0, 0}, {8, 0}, {0, 8});  // clockwise on screen
    TriangleSetup s = setupTriangle(t);
    ASSERT_GT(s.doubleArea, 0);
    EXPECT_TRUE(s.edges[2].topLeft);   // v0 → v1: horizontal, interior below: top
    EXPECT_TRUE(s.edges[1].topLeft);   // v2 → v0: runs upwards: left
    EXPECT_FALSE(s.edges[0].topLeft);  // v1 → v2: the hypotenuse, bottom-right
}
