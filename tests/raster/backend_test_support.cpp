#include "backend_test_support.hpp"

#include <algorithm>
#include <bit>
#include <iomanip>
#include <sstream>

namespace rasterpipe::test {

namespace {

// Twice the signed area of (a, b, p); > 0 when p is to the right of a → b as displayed (y down).
std::int64_t orientation(GridPoint a, GridPoint b, GridPoint p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

int signOf(std::int64_t v) { return (v > 0) - (v < 0); }

// D3D11: "A top edge is an edge that is exactly horizontal and is above the other edges"
// (the third vertex is below it: larger y, rows run down); "a left edge is an edge that is
// not exactly horizontal and is on the left side of the triangle" (the third vertex is to
// its right).
bool isTopOrLeftEdge(GridPoint a, GridPoint b, GridPoint third) {
    if (a.y == b.y) return third.y > a.y;
    // The third vertex's x against the edge's x at the third vertex's height, without division.
    std::int64_t right = (third.x - a.x) * (b.y - a.y) - (third.y - a.y) * (b.x - a.x);
    return signOf(right) * signOf(b.y - a.y) > 0;
}

bool sameBits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

}  // namespace

GridPoint toGrid(Vec2d p) {
    double gx = p.x * kGridUnitsPerPixel, gy = p.y * kGridUnitsPerPixel;
    EXPECT_EQ(gx, std::round(gx)) << "x = " << p.x << " is not on the 1/16-pixel grid";
    EXPECT_EQ(gy, std::round(gy)) << "y = " << p.y << " is not on the 1/16-pixel grid";
    return {static_cast<std::int64_t>(std::llround(gx)), static_cast<std::int64_t>(std::llround(gy))};
}

bool topLeftRuleCovers(const std::array<GridPoint, 3>& t, GridPoint p) {
    std::int64_t area = orientation(t[0], t[1], t[2]);
    if (area == 0) return false;
    for (int i = 0; i < 3; ++i) {
        GridPoint a = t[static_cast<std::size_t>(i)], b = t[static_cast<std::size_t>((i + 1) % 3)];
        GridPoint third = t[static_cast<std::size_t>((i + 2) % 3)];
        std::int64_t inside = orientation(a, b, p) * signOf(area);  // > 0 on the third vertex's side
        if (inside < 0) return false;
        if (inside == 0 && !isTopOrLeftEdge(a, b, third)) return false;
    }
    return true;
}

ScreenVertex colouredVertex(Vec2d position, double depth, Vec4f color, double inverseW) {
    ScreenVertex v;
    v.position = position;
    v.depth = depth;
    v.inverseW = inverseW;
    v.varyings.setColor(color);
    return v;
}

ScreenTriangle flatTriangle(Vec2d a, Vec2d b, Vec2d c, double depth, Vec4f color, int id) {
    ScreenTriangle t;
    t.vertices = {colouredVertex(a, depth, color), colouredVertex(b, depth, color), colouredVertex(c, depth, color)};
    t.faceNormal = {static_cast<float>(id), 0, 0};
    t.primitiveIndex = static_cast<std::uint32_t>(id);
    return t;
}

void RecordingShader::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    const int id = triangleIdOf(batch);
    for (int lane = 0; lane < batch.laneCount(); ++lane) {
        out.setColor(lane, {batch.varyings[kVaryingColorR][lane], batch.varyings[kVaryingColorG][lane],
                            batch.varyings[kVaryingColorB][lane], batch.varyings[kVaryingColorA][lane]});
        if (discard_ && discard_(id, batch.laneX(lane), batch.laneY(lane))) out.discardMask |= 1u << lane;
    }
    std::lock_guard lock(mutex_);
    for (int lane = 0; lane < batch.laneCount(); ++lane)
        if (batch.isLive(lane)) ++liveLanes_[{id, batch.laneX(lane), batch.laneY(lane)}];
    if (keepBatches_) batches_.push_back(batch);
}

std::map<std::tuple<int, int, int>, int> RecordingShader::liveLanes() const {
    std::lock_guard lock(mutex_);
    return liveLanes_;
}

std::vector<FragmentBatch> RecordingShader::batches() const {
    std::lock_guard lock(mutex_);
    return batches_;
}

void RecordingShader::clear() {
    std::lock_guard lock(mutex_);
    liveLanes_.clear();
    batches_.clear();
}

ExpectedDraw modelFlatTriangles(const std::vector<ScreenTriangle>& triangles, const DrawState& state,
                                Framebuffer& fb, const DiscardRule& discard) {
    ExpectedDraw e;
    const auto pattern = samplePattern(fb.samplesPerPixel());
    for (const ScreenTriangle& t : triangles) {
        std::array<GridPoint, 3> g{toGrid(t.vertices[0].position), toGrid(t.vertices[1].position),
                                   toGrid(t.vertices[2].position)};
        if (orientation(g[0], g[1], g[2]) == 0) continue;
        ++e.statistics.trianglesRasterized;
        const float depth = static_cast<float>(t.vertices[0].depth);
        const Vec4f color = t.vertices[0].varyings.color();
        const int id = static_cast<int>(t.faceNormal.x);
        // Pixels whose area meets the triangle's bounding box (a speed-up only: the rule decides).
        auto pixelOf = [](std::int64_t g) { return static_cast<int>(std::floor(static_cast<double>(g) / kGridUnitsPerPixel)); };
        const int x0 = std::max(0, pixelOf(std::min({g[0].x, g[1].x, g[2].x})));
        const int x1 = std::min(fb.width() - 1, pixelOf(std::max({g[0].x, g[1].x, g[2].x})));
        const int y0 = std::max(0, pixelOf(std::min({g[0].y, g[1].y, g[2].y})));
        const int y1 = std::min(fb.height() - 1, pixelOf(std::max({g[0].y, g[1].y, g[2].y})));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                std::uint32_t covered = 0, passed = 0;
                for (std::size_t s = 0; s < pattern.size(); ++s) {
                    if (!topLeftRuleCovers(g, samplePoint(x, y, pattern[s]))) continue;
                    covered |= 1u << s;
                    if (!state.depthTest || depth < fb.depth(x, y, static_cast<int>(s))) passed |= 1u << s;
                }
                if (covered == 0) continue;
                e.statistics.samplesCovered += static_cast<std::uint64_t>(std::popcount(covered));
                if (passed == 0) {  // early depth: no sample passed, no shading
                    ++e.statistics.fragmentsDepthRejected;
                    continue;
                }
                ++e.statistics.fragmentsShaded;
                e.shaded[{id, x, y}] = 1;
                if (discard && discard(id, x, y)) {
                    ++e.statistics.fragmentsDiscarded;
                    continue;
                }
                e.statistics.samplesPassedDepth += static_cast<std::uint64_t>(std::popcount(passed));
                for (int s = 0; s < fb.samplesPerPixel(); ++s) {
                    if (!(passed & (1u << s))) continue;
                    Vec4f& dst = fb.color(x, y, s);
                    dst = state.blend == BlendMode::AlphaOver ? alphaOver(color, dst) : color;
                    if (state.depthWrite) fb.depth(x, y, s) = depth;
                }
            }
        }
    }
    return e;
}

FrameDifference compareFrames(const Framebuffer& actual, const Framebuffer& expected) {
    constexpr std::size_t kPlacesKept = 8;
    FrameDifference d;
    for (int y = 0; y < actual.height(); ++y)
        for (int x = 0; x < actual.width(); ++x)
            for (int s = 0; s < actual.samplesPerPixel(); ++s) {
                ++d.samples;
                const Vec4f a = actual.color(x, y, s), b = expected.color(x, y, s);
                bool colourSame = true;
                for (std::size_t k = 0; k < 4; ++k) {
                    if (sameBits(a[k], b[k])) continue;
                    colourSame = false;
                    d.worstColour = std::max(d.worstColour, std::abs(a[k] - b[k]));
                }
                if (!colourSame && d.colourDiffering++ < kPlacesKept) {
                    std::ostringstream where;
                    where << std::setprecision(9) << "pixel " << x << "," << y << " sample " << s << ": colour (" << a.x << ", " << a.y << ", "
                          << a.z << ", " << a.w << ") against (" << b.x << ", " << b.y << ", " << b.z << ", " << b.w
                          << ")";
                    d.colourPlaces.push_back(where.str());
                }
                const float da = actual.depth(x, y, s), db = expected.depth(x, y, s);
                if (!sameBits(da, db) && d.depthDiffering++ < kPlacesKept) {
                    std::ostringstream where;
                    where << std::setprecision(9) << "pixel " << x << "," << y << " sample " << s << ": depth " << da << " against " << db;
                    d.depthPlaces.push_back(where.str());
                }
            }
    return d;
}

::testing::AssertionResult framebuffersEqual(const Framebuffer& actual, const Framebuffer& expected) {
    if (actual.width() != expected.width() || actual.height() != expected.height() ||
        actual.samplesPerPixel() != expected.samplesPerPixel())
        return ::testing::AssertionFailure() << "framebuffers of different shapes";
    const FrameDifference d = compareFrames(actual, expected);
    if (d.colourDiffering == 0 && d.depthDiffering == 0) return ::testing::AssertionSuccess();
    ::testing::AssertionResult failure = ::testing::AssertionFailure();
    failure << d.colourDiffering << " colour and " << d.depthDiffering << " depth samples of " << d.samples
            << " differ (actual against expected):";
    for (const std::string& place : d.colourPlaces) failure << "\n  " << place;
    for (const std::string& place : d.depthPlaces) failure << "\n  " << place;
    return failure;
}

void expectSameStatistics(const RasterStatistics& actual, const RasterStatistics& expected) {
    EXPECT_EQ(actual.trianglesRasterized, expected.trianglesRasterized);
    EXPECT_EQ(actual.fragmentsShaded, expected.fragmentsShaded);
    EXPECT_EQ(actual.fragmentsDiscarded, expected.fragmentsDiscarded);
    EXPECT_EQ(actual.fragmentsDepthRejected, expected.fragmentsDepthRejected);
    EXPECT_EQ(actual.samplesCovered, expected.samplesCovered);
    EXPECT_EQ(actual.samplesPassedDepth, expected.samplesPassedDepth);
    EXPECT_EQ(actual.fragmentsHidden, expected.fragmentsHidden);
}

void expectSameStatisticsUpToHiddenSurfaces(const RasterStatistics& actual, const RasterStatistics& expected,
                                            int samplesPerPixel) {
    EXPECT_EQ(actual.trianglesRasterized, expected.trianglesRasterized);
    EXPECT_EQ(actual.fragmentsShaded + actual.fragmentsHidden, expected.fragmentsShaded + expected.fragmentsHidden);
    EXPECT_EQ(actual.fragmentsDiscarded, expected.fragmentsDiscarded);
    EXPECT_EQ(actual.fragmentsDepthRejected, expected.fragmentsDepthRejected);
    EXPECT_EQ(actual.samplesCovered, expected.samplesCovered);
    if (samplesPerPixel == 1)
        EXPECT_EQ(actual.samplesPassedDepth + actual.fragmentsHidden, expected.samplesPassedDepth + expected.fragmentsHidden);
    else
        EXPECT_EQ(actual.fragmentsHidden, 0u) << "surfaces are hidden at one sample per pixel only";
}

RasterStatistics expectDrawMatchesModel(RasterBackend& backend, const std::vector<ScreenTriangle>& triangles,
                            const DrawState& state, const RecordingShader& shader, Framebuffer& target,
                            const DiscardRule& discard) {
    EXPECT_EQ(state.shader, &shader);
    // Reused from call to call: copy-assigning keeps the storage, and a fresh frame of several
    // megabytes per draw costs more in page faults than the draw itself.
    static thread_local Framebuffer expectedFrame(1, 1, 1);
    expectedFrame = target;
    ExpectedDraw expected = modelFlatTriangles(triangles, state, expectedFrame, discard);
    RasterStatistics statistics = backend.drawTriangles(triangles, state, target);
    EXPECT_TRUE(framebuffersEqual(target, expectedFrame));
    expectSameStatistics(statistics, expected.statistics);
    auto live = shader.liveLanes();
    EXPECT_EQ(live.size(), expected.shaded.size()) << "pixels shaded as live lanes";
    int reported = 0;
    for (const auto& [key, count] : live) {
        const auto& [id, x, y] = key;
        EXPECT_EQ(count, 1) << "triangle " << id << " shaded pixel " << x << "," << y << " " << count << " times";
        if (!expected.shaded.count(key) && ++reported <= 8)
            ADD_FAILURE() << "triangle " << id << " shaded pixel " << x << "," << y
                          << " as a live lane, where no covered sample passed the depth test";
    }
    for (const auto& [key, count] : expected.shaded) {
        const auto& [id, x, y] = key;
        if (!live.count(key) && ++reported <= 8)
            ADD_FAILURE() << "triangle " << id << " never shaded pixel " << x << "," << y << " as a live lane";
    }
    return statistics;
}

DrawState drawStateFor(const FragmentShader& shader, BlendMode blend, bool depthTest, bool depthWrite) {
    DrawState s;
    s.shader = &shader;
    s.blend = blend;
    s.depthTest = depthTest;
    s.depthWrite = depthWrite;
    return s;
}

Framebuffer clearedFramebuffer(int width, int height, int samples, Vec4f color) {
    Framebuffer fb(width, height, samples);
    fb.clear(color);
    return fb;
}

}  // namespace rasterpipe::test
