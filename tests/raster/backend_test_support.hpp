// Helpers for the back-end contract tests (tests/raster/): the two back ends as a GoogleTest
// parameter, hand-made screen triangles on the 1/16-pixel grid, a thread-safe shader that
// records what it was given, and an expected-frame model written from the contract's words
// (raster_backend.hpp, output_merger.hpp, sample_pattern.hpp), independently of src/raster.
//
// The model: coverage by the top-left rule as the Direct3D 11 functional specification
// states it ("Triangle Rasterization Rules": a sample exactly on an edge is inside when the
// edge is a top edge, horizontal with the triangle below it, or a left edge, not horizontal
// with the triangle to its right), at the D3D11 standard sample positions; one shading per
// pixel where some covered sample passed the LESS depth test (a covered pixel where none did
// is depth-rejected); Replace or straight-alpha
// "over"; depth written for the passed samples when enabled; triangles in submission order.
// It handles only triangles of constant depth whose vertices lie on the 1/16-pixel grid (the
// sample positions' grid), so that every value it predicts is exact.
//
// Does not implement: interpolated depth or varyings (tests that need them compare with a
// formula and state their tolerance), lines and points (test_backend_lines_points.cpp works
// those by hand).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include <rasterpipe/raster/backend_factory.hpp>
#include <rasterpipe/raster/raster_backend.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

namespace rasterpipe::test {

// The GoogleTest parameter name of a back end: "reference" or "tiled".
inline std::string backendParameterName(const ::testing::TestParamInfo<RasterBackendKind>& info) {
    return rasterBackendName(info.param);
}

#define RASTERPIPE_INSTANTIATE_FOR_BOTH_BACKENDS(Suite)                                                     \
    INSTANTIATE_TEST_SUITE_P(BothBackends, Suite,                                                           \
                             ::testing::Values(RasterBackendKind::Reference, RasterBackendKind::Tiled), \
                             ::rasterpipe::test::backendParameterName)

// The sample positions' grid: offsets are in 1/16 pixel (sample_pattern.hpp).
inline constexpr std::int64_t kGridUnitsPerPixel = 16;

struct GridPoint {
    std::int64_t x = 0, y = 0;  // in 1/16 pixel
};

// p in 1/16 pixel; fails the test if p is not on that grid (the model would not be exact).
GridPoint toGrid(Vec2d p);

// The position of sample `offset` of pixel (x, y), in 1/16 pixel.
inline GridPoint samplePoint(int x, int y, SampleOffset offset) {
    return {x * kGridUnitsPerPixel + kGridUnitsPerPixel / 2 + offset.x,
            y * kGridUnitsPerPixel + kGridUnitsPerPixel / 2 + offset.y};
}

// The top-left rule as D3D11 states it, for a triangle on the 1/16 grid in either winding.
bool topLeftRuleCovers(const std::array<GridPoint, 3>& triangle, GridPoint p);

// A screen vertex with a colour (linear RGBA) and depth.
ScreenVertex colouredVertex(Vec2d position, double depth, Vec4f color, double inverseW = 1.0);

// A triangle of constant depth and colour; its id travels in faceNormal.x, which every back
// end hands to the shader unchanged (fragment_batch.hpp: the batch's faceNormal is the
// triangle's), so that a shader knows which triangle a batch belongs to.
ScreenTriangle flatTriangle(Vec2d a, Vec2d b, Vec2d c, double depth, Vec4f color, int id);

inline int triangleIdOf(const FragmentBatch& batch) { return static_cast<int>(batch.faceNormal.x); }

// Which lanes a shader discards: by triangle id and pixel. Empty: none.
using DiscardRule = std::function<bool(int id, int x, int y)>;

// Outputs the interpolated colour varyings of every lane (a constant colour per triangle
// comes out exactly: the perspective weights sum to 1 within a few ulps of a double), discards
// by `discard`, and records, thread-safely (a back end may shade on several threads at once),
// every live lane as (triangle id, x, y) and, when asked, a copy of every batch.
class RecordingShader final : public FragmentShader {
public:
    explicit RecordingShader(DiscardRule discard = {}, bool keepBatches = false)
        : discard_(std::move(discard)), keepBatches_(keepBatches) {}

    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
    bool mayDiscard() const override { return static_cast<bool>(discard_); }

    // (id, x, y) → how often that pixel of that triangle was shaded as a live lane.
    std::map<std::tuple<int, int, int>, int> liveLanes() const;
    std::vector<FragmentBatch> batches() const;
    void clear();

private:
    DiscardRule discard_;
    bool keepBatches_;
    mutable std::mutex mutex_;
    mutable std::map<std::tuple<int, int, int>, int> liveLanes_;
    mutable std::vector<FragmentBatch> batches_;
};

// What the contract says a draw of flat triangles must do, besides the pixels.
struct ExpectedDraw {
    RasterStatistics statistics;
    std::map<std::tuple<int, int, int>, int> shaded;  // (id, x, y) → 1 for each fragment the shader must see
};

// The model of the header: `triangles` (flat, on the 1/16 grid, with the colour of vertex 0)
// drawn in order with `state` into `framebuffer`, discarding by `discard`.
ExpectedDraw modelFlatTriangles(const std::vector<ScreenTriangle>& triangles, const DrawState& state,
                                Framebuffer& framebuffer, const DiscardRule& discard = {});

// Straight-alpha "over" (raster_backend.hpp, BlendMode::AlphaOver), written out.
inline Vec4f alphaOver(Vec4f src, Vec4f dst) {
    float a = src.w;
    return {src.x * a + dst.x * (1 - a), src.y * a + dst.y * (1 - a), src.z * a + dst.z * (1 - a), a + dst.w * (1 - a)};
}

// How two frames of one shape differ, sample by sample, bit for bit.
struct FrameDifference {
    std::uint64_t samples = 0, colourDiffering = 0, depthDiffering = 0;
    float worstColour = 0;                              // the largest |actual − expected| of a channel
    std::vector<std::string> colourPlaces, depthPlaces;  // the first few, for messages
    std::string firstColourDifference() const { return colourPlaces.empty() ? "nowhere" : colourPlaces.front(); }
    std::string firstDepthDifference() const { return depthPlaces.empty() ? "nowhere" : depthPlaces.front(); }
};
FrameDifference compareFrames(const Framebuffer& actual, const Framebuffer& expected);

// Every colour and depth sample equal, bit for bit. Reports the first few differences.
::testing::AssertionResult framebuffersEqual(const Framebuffer& actual, const Framebuffer& expected);

// Every count of RasterStatistics equal (EXPECT_EQ per field, so that a failure names it);
// the stage times are not compared.
void expectSameStatistics(const RasterStatistics& actual, const RasterStatistics& expected);

// The same, for a draw where `actual` may have hidden fragments before shading them
// (raster_backend.hpp, frames) and `expected` shaded each: a hidden fragment counts as one
// shaded and, at one sample per pixel, as one sample written.
void expectSameStatisticsUpToHiddenSurfaces(const RasterStatistics& actual, const RasterStatistics& expected,
                                            int samplesPerPixel);

// Draws `triangles` with `state` and checks the whole result against the model: every
// colour and depth sample bit for bit, the statistics, and which pixels of which triangle
// the shader saw as live lanes (exactly once each). `state.shader` must be `shader`. Returns
// the back end's statistics.
RasterStatistics expectDrawMatchesModel(RasterBackend& backend, const std::vector<ScreenTriangle>& triangles,
                            const DrawState& state, const RecordingShader& shader, Framebuffer& target,
                            const DiscardRule& discard = {});

// A draw state with `shader` and the given merge settings.
DrawState drawStateFor(const FragmentShader& shader, BlendMode blend = BlendMode::Replace, bool depthTest = true,
                       bool depthWrite = true);

// The framebuffer cleared to `color` and depth 1.
Framebuffer clearedFramebuffer(int width, int height, int samples, Vec4f color);

}  // namespace rasterpipe::test
