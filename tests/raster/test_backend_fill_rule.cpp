// The coverage clause of the back-end contract (raster_backend.hpp): the top-left rule at the
// sample positions of sample_pattern.hpp, for 1, 2, 4, 8 and 16 samples, run against every back
// end. A sample exactly on an edge that two triangles share is covered by exactly one of them,
// the one for which the edge is a top edge (horizontal, the triangle below it) or a left edge
// (not horizontal, the triangle to its right) — D3D11 functional specification, "Triangle
// Rasterization Rules"; a mesh is watertight: no sample hit twice, none missed.
#include <gtest/gtest.h>

#include <random>

#include "backend_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::test;

namespace {

constexpr int kSampleCounts[] = {1, 2, 4, 8, 16};
const Vec4f kWhite{1, 1, 1, 1};

class BackendFillRule : public ::testing::TestWithParam<RasterBackendKind> {
protected:
    std::unique_ptr<RasterBackend> backend_ = makeRasterBackend(GetParam());
};

Vec2d pixelsOf(GridPoint p) { return {static_cast<double>(p.x) / 16.0, static_cast<double>(p.y) / 16.0}; }

bool isWhite(const Framebuffer& fb, int x, int y, int s) { return fb.color(x, y, s).x == 1.0f; }

// Half-translucent white over transparent black, no depth test: a sample hit once reads 0.5,
// twice 0.75, never 0 (exact binary fractions), so one draw shows holes and double hits.
constexpr float kHitOnce = 0.5f;

// Every sample of the target: hit exactly once where `inside(sample in 1/16 px)`, never elsewhere.
template <typename Inside>
void expectHitOnceExactlyWhere(const Framebuffer& fb, Inside inside) {
    const auto pattern = samplePattern(fb.samplesPerPixel());
    int failures = 0;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x)
            for (int s = 0; s < fb.samplesPerPixel(); ++s) {
                float value = fb.color(x, y, s).w;
                float expected = inside(samplePoint(x, y, pattern[static_cast<std::size_t>(s)])) ? kHitOnce : 0.0f;
                if (value != expected && ++failures <= 8)
                    ADD_FAILURE() << "pixel " << x << "," << y << " sample " << s << " of " << fb.samplesPerPixel()
                                  << ": " << (value == 0 ? "never hit" : value == kHitOnce ? "hit once" : "hit twice")
                                  << ", expected " << (expected == 0 ? "never hit" : "hit once");
            }
}

}  // namespace

RASTERPIPE_INSTANTIATE_FOR_BOTH_BACKENDS(BackendFillRule);

// Two triangles share an edge through sample s of pixel (63, 63) (next to the corner of four
// 64 × 64 tiles), in seven directions; each triangle is drawn alone, in both windings.
TEST_P(BackendFillRule, SampleOnASharedEdgeBelongsToTheTopOrLeftOwner) {
    constexpr int kPixel = 63;
    const std::array<std::array<int, 2>, 7> directions{{{1, 0}, {0, 1}, {1, 1}, {1, -1}, {2, 1}, {1, -2}, {3, 1}}};
    for (int samples : kSampleCounts) {
        const auto pattern = samplePattern(samples);
        std::array<Framebuffer, 2> drawn{Framebuffer(96, 96, samples), Framebuffer(96, 96, samples)};
        for (int s = 0; s < samples; ++s) {
            const GridPoint p = samplePoint(kPixel, kPixel, pattern[static_cast<std::size_t>(s)]);
            for (auto [dx, dy] : directions) {
                // n: perpendicular to the edge, towards the side whose triangle owns the edge:
                // the right (+x) side of a slanted or vertical edge, the lower (+y) side of a
                // horizontal one.
                int nx = dy, ny = -dx;
                if ((dy != 0 && nx < 0) || (dy == 0 && ny < 0)) nx = -nx, ny = -ny;
                auto at = [&](int ux, int uy) { return pixelsOf({p.x + 16 * 8 * ux, p.y + 16 * 8 * uy}); };
                const Vec2d e0 = at(-dx, -dy), e1 = at(dx, dy);
                const ScreenTriangle owner = flatTriangle(e0, e1, at(nx, ny), 0.5, kWhite, 0);
                const ScreenTriangle other = flatTriangle(e0, e1, at(-nx, -ny), 0.5, kWhite, 1);
                for (bool reversed : {false, true}) {
                    for (int which = 0; which < 2; ++which) {
                        ScreenTriangle t = which == 0 ? owner : other;
                        if (reversed) std::swap(t.vertices[1], t.vertices[2]);
                        drawn[static_cast<std::size_t>(which)].clear({0, 0, 0, 1});
                        RecordingShader shader;
                        SCOPED_TRACE(::testing::Message() << samples << " samples, sample " << s << ", edge direction ("
                                                          << dx << ", " << dy << "), " << (which ? "other" : "owner")
                                                          << (reversed ? ", reversed winding" : ""));
                        expectDrawMatchesModel(*backend_, {t}, drawStateFor(shader, BlendMode::Replace, false, false), shader,
                                               drawn[static_cast<std::size_t>(which)]);
                    }
                    EXPECT_TRUE(isWhite(drawn[0], kPixel, kPixel, s))
                        << samples << " samples: sample " << s << " on the edge (" << dx << ", " << dy
                        << ") is not covered by the triangle whose top or left edge it is";
                    EXPECT_FALSE(isWhite(drawn[1], kPixel, kPixel, s))
                        << samples << " samples: sample " << s << " on the edge (" << dx << ", " << dy
                        << ") is covered by the triangle whose bottom or right edge it is";
                    // Around the edge every sample belongs to exactly one of the two.
                    for (int y = kPixel - 1; y <= kPixel + 1; ++y)
                        for (int x = kPixel - 1; x <= kPixel + 1; ++x)
                            for (int k = 0; k < samples; ++k)
                                EXPECT_NE(isWhite(drawn[0], x, y, k), isWhite(drawn[1], x, y, k))
                                    << samples << " samples: pixel " << x << "," << y << " sample " << k
                                    << " covered by both or by neither triangle of the edge (" << dx << ", " << dy << ")";
                }
            }
        }
    }
}

// A 12 × 12 grid of 8-pixel cells whose interior vertices are jittered on the 1/16-pixel grid
// (the sample grid: many shared edges pass exactly through samples), two triangles per cell
// along alternating diagonals, all in one call over 4 tiles. The outline is the square
// [2, 98)² on whole pixels; samples at offset −8/16 lie exactly on its sides, owned by the
// left and top sides only, hence half-open.
TEST_P(BackendFillRule, JitteredMeshIsWatertightAtEverySampleCount) {
    std::mt19937 random(20260110);
    std::uniform_int_distribution<int> jitter(-40, 40);  // ±2.5 px in 1/16 px
    constexpr int n = 12, cell = 8, origin = 2;
    std::vector<std::vector<Vec2d>> grid(n + 1, std::vector<Vec2d>(n + 1));
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            bool border = i == 0 || j == 0 || i == n || j == n;
            grid[j][i] = Vec2d{origin + i * cell + (border ? 0 : jitter(random) / 16.0),
                               origin + j * cell + (border ? 0 : jitter(random) / 16.0)};
        }
    std::vector<ScreenTriangle> mesh;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            Vec2d a = grid[j][i], b = grid[j][i + 1], c = grid[j + 1][i + 1], d = grid[j + 1][i];
            const int id = static_cast<int>(mesh.size());
            if ((i + j) % 2 == 0) {
                mesh.push_back(flatTriangle(a, b, c, 0.5, {1, 1, 1, kHitOnce}, id));
                mesh.push_back(flatTriangle(a, c, d, 0.5, {1, 1, 1, kHitOnce}, id + 1));
            } else {
                mesh.push_back(flatTriangle(a, b, d, 0.5, {1, 1, 1, kHitOnce}, id));
                mesh.push_back(flatTriangle(b, c, d, 0.5, {1, 1, 1, kHitOnce}, id + 1));
            }
        }
    const std::int64_t lo = origin * 16, hi = (origin + n * cell) * 16;
    for (int samples : kSampleCounts) {
        SCOPED_TRACE(::testing::Message() << samples << " samples");
        RecordingShader shader;
        Framebuffer fb = clearedFramebuffer(100, 100, samples, {0, 0, 0, 0});
        expectDrawMatchesModel(*backend_, mesh, drawStateFor(shader, BlendMode::AlphaOver, false, false), shader, fb);
        expectHitOnceExactlyWhere(fb, [&](GridPoint p) { return p.x >= lo && p.x < hi && p.y >= lo && p.y < hi; });
    }
}

// A fan of 32 triangles around a vertex placed exactly on sample 0 of pixel (64, 64), the
// corner of four tiles, with its rim on the square [40, 88]²: the spokes pass through that
// sample, and each rim vertex is on whole pixels.
TEST_P(BackendFillRule, FanAroundAVertexOnASampleIsWatertight) {
    for (int samples : kSampleCounts) {
        SCOPED_TRACE(::testing::Message() << samples << " samples");
        const Vec2d centre = pixelsOf(samplePoint(64, 64, samplePattern(samples)[0]));
        std::vector<Vec2d> rim;
        for (int k = 0; k < 8; ++k) rim.push_back({40.0 + 6 * k, 40});   // top, left to right
        for (int k = 0; k < 8; ++k) rim.push_back({88, 40.0 + 6 * k});   // right, downwards
        for (int k = 0; k < 8; ++k) rim.push_back({88.0 - 6 * k, 88});   // bottom, right to left
        for (int k = 0; k < 8; ++k) rim.push_back({40, 88.0 - 6 * k});   // left, upwards
        std::vector<ScreenTriangle> fan;
        for (std::size_t k = 0; k < rim.size(); ++k)
            fan.push_back(flatTriangle(centre, rim[k], rim[(k + 1) % rim.size()], 0.5, {1, 1, 1, kHitOnce},
                                       static_cast<int>(k)));
        RecordingShader shader;
        Framebuffer fb = clearedFramebuffer(128, 128, samples, {0, 0, 0, 0});
        expectDrawMatchesModel(*backend_, fan, drawStateFor(shader, BlendMode::AlphaOver, false, false), shader, fb);
        expectHitOnceExactlyWhere(fb, [](GridPoint p) { return p.x >= 640 && p.x < 1408 && p.y >= 640 && p.y < 1408; });
    }
}
