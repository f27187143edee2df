// Frames (raster_backend.hpp: beginFrame … endFrame): the tiled back end holds opaque draws
// back and shades only the fragments that stay visible. The picture must be the reference back
// end's, drawing every draw at once, bit for bit, whatever is mixed in between (blended draws,
// a shader that discards, lines, multisampling) and for any thread count; the shader must see
// each visible fragment once and no hidden one. Triangles here have interpolated depth and
// per-vertex colours with perspective (1/w differing per vertex), on no particular grid, so
// that every interpolation path runs; depths come from a small set too, so that ties (LESS:
// the first drawn stays) are frequent.
#include <gtest/gtest.h>

#include <random>

#include <rasterpipe/parallel/thread_limit.hpp>

#include "backend_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::test;

namespace {

std::vector<ScreenTriangle> randomDraw(std::mt19937& random, int count, int width, int height, int firstId) {
    std::uniform_real_distribution<double> unit(0, 1);
    std::uniform_int_distribution<int> sizeClass(0, 3);
    std::uniform_int_distribution<int> depthLevel(1, 4);
    const double sizes[] = {2, 12, 70, 400};
    std::vector<ScreenTriangle> triangles;
    while (static_cast<int>(triangles.size()) < count) {
        const double size = sizes[sizeClass(random)];
        const Vec2d centre{unit(random) * width, unit(random) * height};
        const bool flat = unit(random) < 0.5;  // constant depth from the set: ties
        const double flatDepth = depthLevel(random) / 5.0;
        ScreenTriangle t;
        for (ScreenVertex& v : t.vertices) {
            const Vec2d p{std::clamp(centre.x + (unit(random) - 0.5) * size, 0.0, static_cast<double>(width)),
                          std::clamp(centre.y + (unit(random) - 0.5) * size, 0.0, static_cast<double>(height))};
            v = colouredVertex(p, flat ? flatDepth : 0.1 + 0.8 * unit(random),
                               {static_cast<float>(unit(random)), static_cast<float>(unit(random)),
                                static_cast<float>(unit(random)), 1.0f},
                               0.2 + unit(random));
        }
        const auto& a = t.vertices[0].position;
        const auto& b = t.vertices[1].position;
        const auto& c = t.vertices[2].position;
        if (std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) < 1.0) continue;  // not degenerate once snapped
        const int id = firstId + static_cast<int>(triangles.size());
        t.faceNormal = {static_cast<float>(id), 0, 0};
        t.primitiveIndex = static_cast<std::uint32_t>(id);
        triangles.push_back(t);
    }
    return triangles;
}

enum class Mixed { Nothing, BlendedDraw, DiscardingDraw, Lines };

struct Frame {
    std::vector<std::vector<ScreenTriangle>> draws;  // opaque, non-discarding unless `mixed` says otherwise
    std::vector<Mixed> kindOf;
};

Frame randomFrame(std::uint32_t seed, int width, int height, bool mix) {
    std::mt19937 random(seed);
    Frame frame;
    int id = 0;
    for (int draw = 0; draw < 24; ++draw) {
        frame.draws.push_back(randomDraw(random, draw % 5 == 0 ? 300 : 20, width, height, id));
        id += static_cast<int>(frame.draws.back().size());
        Mixed kind = Mixed::Nothing;
        if (mix && draw % 6 == 2) kind = Mixed::BlendedDraw;
        if (mix && draw % 6 == 4) kind = Mixed::DiscardingDraw;
        if (mix && draw % 6 == 5) kind = Mixed::Lines;
        frame.kindOf.push_back(kind);
    }
    return frame;
}

struct Drawn {
    RasterStatistics statistics;
    std::map<std::tuple<int, int, int>, int> opaqueLanes;  // what the opaque shader saw
};

// Draws the frame; inside beginFrame/endFrame when `asFrame`.
Drawn drawFrame(RasterBackend& backend, const Frame& frame, Framebuffer& target, bool asFrame) {
    RecordingShader opaque;  // never discards: may be held back
    RecordingShader others;  // blended draws and lines (lines have no triangle id)
    RecordingShader discarding([](int id, int x, int y) { return (id + x + y) % 3 == 0; });
    Drawn drawn;
    if (asFrame) backend.beginFrame(target);
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        DrawState state = drawStateFor(opaque);
        switch (frame.kindOf[i]) {
            case Mixed::Nothing: break;
            case Mixed::BlendedDraw: state = drawStateFor(others, BlendMode::AlphaOver, true, false); break;
            case Mixed::DiscardingDraw: state = drawStateFor(discarding); break;
            case Mixed::Lines: {
                std::vector<ScreenLine> lines;
                for (const ScreenTriangle& t : frame.draws[i]) lines.push_back({{t.vertices[0], t.vertices[1]}});
                drawn.statistics += backend.drawLines(lines, drawStateFor(others), target);
                continue;
            }
        }
        drawn.statistics += backend.drawTriangles(frame.draws[i], state, target);
    }
    if (asFrame) drawn.statistics += backend.endFrame(target);
    drawn.opaqueLanes = opaque.liveLanes();
    return drawn;
}

struct FrameCase {
    int width, height, samples;
    bool mix;
};

class HiddenSurfaceRemoval : public ::testing::TestWithParam<FrameCase> {};

TEST_P(HiddenSurfaceRemoval, FrameEqualsReferenceBitForBitAndShadesOnlyVisibleFragments) {
    const FrameCase c = GetParam();
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        const Frame frame = randomFrame(seed, c.width, c.height, c.mix);
        Framebuffer expected = clearedFramebuffer(c.width, c.height, c.samples, {0.1f, 0.2f, 0.3f, 1});
        auto reference = makeRasterBackend(RasterBackendKind::Reference);
        const Drawn byReference = drawFrame(*reference, frame, expected, false);
        for (int threads : {1, 3}) {
            ThreadLimit limit(threads);
            Framebuffer actual = clearedFramebuffer(c.width, c.height, c.samples, {0.1f, 0.2f, 0.3f, 1});
            auto tiled = makeRasterBackend(RasterBackendKind::Tiled);
            const Drawn byTiled = drawFrame(*tiled, frame, actual, true);
            SCOPED_TRACE(::testing::Message() << "seed " << seed << ", " << threads << " threads");
            EXPECT_TRUE(framebuffersEqual(actual, expected));
            expectSameStatisticsUpToHiddenSurfaces(byTiled.statistics, byReference.statistics, c.samples);
            if (c.samples == 1) {
                EXPECT_GT(byTiled.statistics.fragmentsHidden, 0u) << "the frames overlap: something must be hidden";
            }
            // The opaque shader saw each fragment at most once, and only fragments the reference shaded.
            for (const auto& [lane, times] : byTiled.opaqueLanes) {
                EXPECT_EQ(times, 1) << "shaded twice";
                EXPECT_TRUE(byReference.opaqueLanes.count(lane)) << "a fragment the reference never shaded";
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Frames, HiddenSurfaceRemoval,
                         ::testing::Values(FrameCase{300, 200, 1, false}, FrameCase{301, 203, 1, false},
                                           FrameCase{301, 203, 1, true}, FrameCase{130, 90, 4, true}),
                         [](const ::testing::TestParamInfo<FrameCase>& info) {
                             return std::to_string(info.param.width) + "x" + std::to_string(info.param.height) + "_" +
                                    std::to_string(info.param.samples) + "spp" + (info.param.mix ? "_mixed" : "_opaque");
                         });

// Outside a frame, a draw is complete when drawTriangles returns: the framebuffer is the
// reference's after each draw, not only at the end.
TEST(HiddenSurfaceRemoval, OutsideAFrameEveryDrawCompletesAtOnce) {
    const Frame frame = randomFrame(7, 200, 150, false);
    Framebuffer expected = clearedFramebuffer(200, 150, 1, {0, 0, 0, 1});
    Framebuffer actual = clearedFramebuffer(200, 150, 1, {0, 0, 0, 1});
    auto reference = makeRasterBackend(RasterBackendKind::Reference);
    auto tiled = makeRasterBackend(RasterBackendKind::Tiled);
    RecordingShader shader;
    for (const auto& draw : frame.draws) {
        reference->drawTriangles(draw, drawStateFor(shader), expected);
        const RasterStatistics s = tiled->drawTriangles(draw, drawStateFor(shader), actual);
        EXPECT_EQ(s.fragmentsHidden, 0u);
        ASSERT_TRUE(framebuffersEqual(actual, expected));
    }
}

}  // namespace
