// Every clause at once, on random frames, against the model of backend_test_support.hpp, for
// every back end: a few hundred triangles of every size (sub-pixel to larger than the targets'
// 64 × 64 tiles), both windings, vertices on the sample grid so that edges often pass exactly
// through samples, depths from a set of three so that ties are frequent, all in one call, on
// targets of even and of odd width and height; and tens of thousands of small ones in one call
// (more than a back end is likely to set up or bin at once). Then the whole frame (every colour
// and depth sample, bit for bit), the statistics and the live lanes must be the model's. A back
// end that reorders, drops a triangle from a tile or a batch, shades late, double-counts a
// tile-straddling pixel or breaks the fill rule differs somewhere.
#include <gtest/gtest.h>

#include <random>

#include "backend_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::test;

namespace {

struct FrameSize {
    int width, height;
};
constexpr FrameSize kEven{300, 200}, kOdd{301, 203};

class BackendRandomFrames : public ::testing::TestWithParam<RasterBackendKind> {
protected:
    std::unique_ptr<RasterBackend> backend_ = makeRasterBackend(GetParam());
};

// Colours and alphas are multiples of 1/4 and alpha 1/2 for translucent triangles: "over" then
// multiplies by 1/2 only, which is exact, so the model's float arithmetic and any back end's
// (fused or not, in any evaluation order) round the same sums the same way.
std::vector<ScreenTriangle> randomTriangles(std::uint32_t seed, int count, float alpha, FrameSize frame,
                                           int largestSizeClass = 3) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> quarter(0, 4);
    std::uniform_int_distribution<int> depthIndex(1, 3);
    std::uniform_int_distribution<int> sizeClass(0, largestSizeClass);
    std::uniform_real_distribution<double> unit(0, 1);
    const double sizes[] = {1.5, 8, 50, 260};
    auto onGrid = [](double v, double limit) { return std::round(std::clamp(v, 0.0, limit) * 16) / 16; };
    std::vector<ScreenTriangle> triangles;
    while (static_cast<int>(triangles.size()) < count) {
        const double size = sizes[sizeClass(random)];
        const Vec2d centre{unit(random) * frame.width, unit(random) * frame.height};
        std::array<Vec2d, 3> v;
        for (Vec2d& p : v)
            p = {onGrid(centre.x + (unit(random) - 0.5) * size, frame.width),
                 onGrid(centre.y + (unit(random) - 0.5) * size, frame.height)};
        const double area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
        if (area == 0) continue;  // back ends take no degenerate triangles (raster_backend.hpp)
        const Vec4f color{quarter(random) / 4.0f, quarter(random) / 4.0f, quarter(random) / 4.0f, alpha};
        const int id = static_cast<int>(triangles.size());
        triangles.push_back(flatTriangle(v[0], v[1], v[2], depthIndex(random) / 4.0, color, id));
    }
    return triangles;
}

constexpr int kSampleCounts[] = {1, 4, 16};

}  // namespace

RASTERPIPE_INSTANTIATE_FOR_BOTH_BACKENDS(BackendRandomFrames);

// Even and odd sizes in turn (an odd height moves GL's quad grid by a row against the image).
FrameSize sizeFor(int samples) { return samples == 4 || samples == 8 ? kOdd : kEven; }

TEST_P(BackendRandomFrames, OpaqueTrianglesWithDepthTies) {
    for (int samples : kSampleCounts) {
        SCOPED_TRACE(::testing::Message() << samples << " samples");
        const FrameSize size = sizeFor(samples);
        RecordingShader shader;
        Framebuffer fb = clearedFramebuffer(size.width, size.height, samples, {0.25f, 0.25f, 0.25f, 1});
        expectDrawMatchesModel(*backend_, randomTriangles(1000u + static_cast<unsigned>(samples), 300, 1.0f, size),
                               drawStateFor(shader, BlendMode::Replace, true, true), shader, fb);
    }
}

TEST_P(BackendRandomFrames, WithoutDepthTestTheLastTriangleWins) {
    RecordingShader shader;
    Framebuffer fb = clearedFramebuffer(kOdd.width, kOdd.height, 4, {0, 0, 0, 1});
    expectDrawMatchesModel(*backend_, randomTriangles(2000u, 300, 1.0f, kOdd),
                           drawStateFor(shader, BlendMode::Replace, false, false), shader, fb);
}

// glTF BLEND: translucent triangles over an opaque layer, depth-tested but not written.
TEST_P(BackendRandomFrames, TranslucentTrianglesOverAnOpaqueLayer) {
    for (int samples : kSampleCounts) {
        SCOPED_TRACE(::testing::Message() << samples << " samples");
        const FrameSize size = sizeFor(samples);
        RecordingShader shader;
        Framebuffer fb = clearedFramebuffer(size.width, size.height, samples, {0, 0, 0, 1});
        expectDrawMatchesModel(*backend_, randomTriangles(3000u + static_cast<unsigned>(samples), 120, 1.0f, size),
                               drawStateFor(shader, BlendMode::Replace, true, true), shader, fb);
        shader.clear();
        expectDrawMatchesModel(*backend_, randomTriangles(4000u + static_cast<unsigned>(samples), 300, 0.5f, size),
                               drawStateFor(shader, BlendMode::AlphaOver, true, false), shader, fb);
    }
}

// Alpha-masked: the shader discards some pixels of some triangles.
TEST_P(BackendRandomFrames, DiscardedFragmentsLeaveNoTrace) {
    DiscardRule rule = [](int id, int x, int y) { return id % 3 == 0 && (x * 7 + y * 3) % 4 == 0; };
    for (int samples : {1, 8}) {
        SCOPED_TRACE(::testing::Message() << samples << " samples");
        const FrameSize size = sizeFor(samples);
        RecordingShader shader(rule);
        Framebuffer fb = clearedFramebuffer(size.width, size.height, samples, {0, 0, 0, 1});
        expectDrawMatchesModel(*backend_, randomTriangles(5000u + static_cast<unsigned>(samples), 300, 1.0f, size),
                               drawStateFor(shader, BlendMode::Replace, true, true), shader, fb, rule);
    }
}

// 40,000 triangles of up to 8 pixels in one call, opaque with depth ties, then translucent.
TEST_P(BackendRandomFrames, TensOfThousandsOfTrianglesInOneCall) {
    RecordingShader shader;
    Framebuffer fb = clearedFramebuffer(kOdd.width, kOdd.height, 1, {0, 0, 0, 1});
    expectDrawMatchesModel(*backend_, randomTriangles(6000u, 40000, 1.0f, kOdd, 1),
                           drawStateFor(shader, BlendMode::Replace, true, true), shader, fb);
    shader.clear();
    expectDrawMatchesModel(*backend_, randomTriangles(7000u, 40000, 0.5f, kOdd, 1),
                           drawStateFor(shader, BlendMode::AlphaOver, true, false), shader, fb);
}
