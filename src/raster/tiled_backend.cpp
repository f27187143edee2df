// The tiled back end: triangles set up in parallel, binned into screen tiles, and the tiles
// rasterized in parallel, each walking its triangles in submission order; inside a tile,
// hierarchical edge tests (whole 8×8 blocks rejected or accepted at once), at one sample per
// pixel a SIMD kernel for a block's coverage, depth and depth test (block_coverage.hpp), the
// depth test before shading, fragment shading in batches of 2×2 quads (fragment_batch.hpp)
// whose varyings are interpolated lane-parallel (batch_interpolation.hpp), and, within a frame
// (raster_backend.hpp), hidden-surface removal for opaque draws (below, kMaxHeldBackDraw).
//
// Exactness: coverage, depth and every shader input are computed by the same operations as in
// the reference back end (coversPoint, barycentricAt, interpolateDepth, fragment_quad.hpp),
// on the same integers and doubles, and each pixel's fragments are merged in the same order;
// so the framebuffer is bit-identical to the reference back end's, for any thread count.
// What runs in parallel never shares a pixel: a tile belongs to one task at a time.
//
// Does not implement: tile-local framebuffer storage (tiles write the shared Framebuffer
// directly), hierarchical depth (a tile's depth range), SIMD coverage for multisampling (2×2
// quads, sample by sample, in doubles), hidden-surface removal for multisampling or for draws
// larger than kMaxHeldBackDraw triangles (drawn at once, as outside a frame).
#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include <tbb/parallel_for.h>

#include <rasterpipe/raster/stage_clock.hpp>
#include <rasterpipe/parallel/parallel_for.hpp>
#include <rasterpipe/raster/backend_factory.hpp>
#include <rasterpipe/raster/block_coverage.hpp>
#include <rasterpipe/raster/fragment_quad.hpp>
#include <rasterpipe/raster/output_merger.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

namespace rasterpipe {

namespace {

constexpr int kTileSize = 64;             // pixels; a tile's colour and depth fit in L2 at 16 samples
constexpr std::size_t kTrianglesPerChunk = std::size_t{1} << 14;  // set up, binned, drawn together
constexpr int kBinningSlices = 16;        // a chunk is binned in this many fixed slices (any thread count)
constexpr std::size_t kSetupGrain = 256;  // triangles per setup task

// A pixel rectangle, inclusive.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool empty() const { return x1 < x0 || y1 < y0; }
};

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// Tiles cover the image on the 2×2 quad grid of fragment_batch.hpp: quads are aligned to GL's
// window origin at the bottom, so with an odd image height the quads (and the tiles) start at
// image row −1. A quad then never straddles two tiles.
struct TileGrid {
    int width = 0, height = 0;
    int originY = 0;  // image row of the first tile's top: 0, or −1 for an odd height
    int columns = 0, rows = 0;

    TileGrid(int w, int h) : width(w), height(h), originY(-(h & 1)) {
        columns = (w + kTileSize - 1) / kTileSize;
        rows = (h - originY + kTileSize - 1) / kTileSize;
    }
    int count() const { return columns * rows; }
    int columnOf(int x) const { return x / kTileSize; }
    int rowOf(int y) const { return (y - originY) / kTileSize; }
    PixelRect rect(int tile) const {
        int tx = tile % columns, ty = tile / columns;
        return {tx * kTileSize, originY + ty * kTileSize, tx * kTileSize + kTileSize - 1,
                originY + ty * kTileSize + kTileSize - 1};
    }
};

// The box that holds every sample position of pixels x0 … x1 (fixed point), for the trivial
// tests: an edge function is affine, so its extremes over the box are at the corners.
struct SampleBounds {
    std::int64_t minDx = 0, maxDx = 0, minDy = 0, maxDy = 0;  // from the pixel centre

    explicit SampleBounds(std::span<const SampleOffset> pattern) {
        constexpr std::int64_t kUnitsPerOffset = kSubpixelScale / kSamplePatternUnitsPerPixel;
        minDx = maxDx = pattern[0].x * kUnitsPerOffset;
        minDy = maxDy = pattern[0].y * kUnitsPerOffset;
        for (const SampleOffset& o : pattern) {
            minDx = std::min<std::int64_t>(minDx, o.x * kUnitsPerOffset);
            maxDx = std::max<std::int64_t>(maxDx, o.x * kUnitsPerOffset);
            minDy = std::min<std::int64_t>(minDy, o.y * kUnitsPerOffset);
            maxDy = std::max<std::int64_t>(maxDy, o.y * kUnitsPerOffset);
        }
    }
};

enum class BlockCoverage { None, Partial, Full };

// Whether every sample of the pixels in `r` is outside one edge (None), inside all three
// (Full), or neither (Partial), by the fill rule of coversPoint.
BlockCoverage classifyBlock(const TriangleSetup& setup, const PixelRect& r, const SampleBounds& bounds) {
    const FixedPoint2 lo{r.x0 * kSubpixelScale + kSubpixelHalf + bounds.minDx,
                         r.y0 * kSubpixelScale + kSubpixelHalf + bounds.minDy};
    const FixedPoint2 hi{r.x1 * kSubpixelScale + kSubpixelHalf + bounds.maxDx,
                         r.y1 * kSubpixelScale + kSubpixelHalf + bounds.maxDy};
    bool full = true;
    for (const EdgeFunction& e : setup.edges) {
        std::int64_t a = e.evaluate(lo), b = e.evaluate({hi.x, lo.y});
        std::int64_t c = e.evaluate({lo.x, hi.y}), d = e.evaluate(hi);
        std::int64_t low = std::min({a, b, c, d}) + e.bias, high = std::max({a, b, c, d}) + e.bias;
        if (high < 0) return BlockCoverage::None;
        if (low < 0) full = false;
    }
    return full ? BlockCoverage::Full : BlockCoverage::Partial;
}

// Calls visit(bx, by, block, coverage) for each 8×8 block of the tile (on the tile's grid, so on
// the quad grid) that the triangle's box reaches and that is not wholly outside it; `block` is
// the part of the block inside `box`.
template <typename Visit>
void forEachBlock(const TriangleSetup& setup, const PixelRect& tileRect, const PixelRect& box,
                  const SampleBounds& bounds, const Visit& visit) {
    for (int by = tileRect.y0; by <= tileRect.y1; by += kBlockSize) {
        if (by + kBlockSize - 1 < box.y0 || by > box.y1) continue;
        for (int bx = tileRect.x0; bx <= tileRect.x1; bx += kBlockSize) {
            if (bx + kBlockSize - 1 < box.x0 || bx > box.x1) continue;
            const PixelRect block = intersect({bx, by, bx + kBlockSize - 1, by + kBlockSize - 1}, box);
            const BlockCoverage coverage = classifyBlock(setup, block, bounds);
            if (coverage != BlockCoverage::None) visit(bx, by, block, coverage);
        }
    }
}

// The block kernel's question for the part `block` of the block at (bx, by).
BlockQuery blockQuery(int bx, int by, const PixelRect& block, BlockCoverage coverage, bool depthTest,
                      Framebuffer& target) {
    BlockQuery query;
    query.x = bx;
    query.y = by;
    query.rowBegin = block.y0 - by;
    query.rowEnd = block.y1 - by + 1;
    query.columns = static_cast<std::uint8_t>(((1u << (block.x1 - bx + 1)) - 1u) & ~((1u << (block.x0 - bx)) - 1u));
    query.fullyCovered = coverage == BlockCoverage::Full;
    query.depthTest = depthTest;
    query.depth = target.depthSamples(0, 0);
    query.depthStride = target.width();
    return query;
}

// A batch being filled, with what the output merger needs for each of its lanes.
struct PendingBatch {
    FragmentBatch batch;
    const TriangleSetup* setup = nullptr;  // the batch's triangle
    FragmentBatchOutput output;
    std::uint32_t passed[kMaxBatchLanes] = {};                   // samples that passed depth
    float depths[kMaxBatchLanes][kMaxSamplesPerPixel] = {};      // their depths
};

// A triangle's edge functions and depth, ready for evaluating a quad's samples. Edge values
// are exact integers (fixed_point.hpp: below 2^47) and held as doubles, exactly: so the
// coverage test is coversPoint's and the depth is barycentricAt + interpolateDepth's, to the
// bit, while each sample costs a few additions.
struct QuadEdges {
    double centre[3][2] = {};   // edge value change per pixel step in x and y
    double sampleOffset[3][kMaxSamplesPerPixel] = {};  // from the pixel centre to sample s
    double bias[3] = {};
    double inverseArea = 0;
    double depth[3] = {};
    int samples = 1;
    const TriangleSetup* setup = nullptr;

    QuadEdges(const TriangleSetup& s, std::span<const SampleOffset> pattern) : setup(&s) {
        constexpr std::int64_t kUnitsPerOffset = kSubpixelScale / kSamplePatternUnitsPerPixel;
        samples = static_cast<int>(pattern.size());
        for (int i = 0; i < 3; ++i) {
            const EdgeFunction& e = s.edges[static_cast<std::size_t>(i)];
            centre[i][0] = static_cast<double>(e.stepX * kSubpixelScale);
            centre[i][1] = static_cast<double>(e.stepY * kSubpixelScale);
            bias[i] = static_cast<double>(e.bias);
            for (int k = 0; k < samples; ++k) {
                const SampleOffset& o = pattern[static_cast<std::size_t>(k)];
                sampleOffset[i][k] = static_cast<double>(e.stepX * o.x * kUnitsPerOffset + e.stepY * o.y * kUnitsPerOffset);
            }
            depth[i] = s.vertices[static_cast<std::size_t>(i)].depth;
        }
        inverseArea = 1.0 / static_cast<double>(s.doubleArea);
    }
};

// Coverage, depth and the depth test of the four pixels of the quad whose top-left pixel is
// (qx, qy), limited to `rect`; the passed samples and their depths go to the batch's next
// quad. Returns its live lanes (lane 0 = lower-left pixel, as fragment_batch.hpp orders them).
std::uint32_t rasterizeQuad(const QuadEdges& edges, int qx, int qy, const PixelRect& rect, bool fullyCovered,
                            const Framebuffer& target, const DrawState& state, PendingBatch& pending,
                            RasterStatistics& stats) {
    const FixedPoint2 topLeft = samplePosition(qx, qy, 0, 0);
    double e[3];
    for (int i = 0; i < 3; ++i) e[i] = static_cast<double>(edges.setup->edges[static_cast<std::size_t>(i)].evaluate(topLeft));
    const int firstLane = pending.batch.quadCount * kQuadLanes;
    std::uint32_t live = 0;
    for (int corner = 0; corner < kQuadLanes; ++corner) {
        const int dx = corner & 1, dy = 1 - (corner >> 1);
        const int x = qx + dx, y = qy + dy;
        if (x < rect.x0 || x > rect.x1 || y < rect.y0 || y > rect.y1) continue;
        double pixel[3];
        for (int i = 0; i < 3; ++i) pixel[i] = e[i] + dx * edges.centre[i][0] + dy * edges.centre[i][1];
        float* depths = pending.depths[firstLane + corner];
        std::uint32_t coverage = 0;
        for (int s = 0; s < edges.samples; ++s) {
            const double v0 = pixel[0] + edges.sampleOffset[0][s];
            const double v1 = pixel[1] + edges.sampleOffset[1][s];
            if (!fullyCovered) {
                const double v2 = pixel[2] + edges.sampleOffset[2][s];
                if (v0 + edges.bias[0] < 0 || v1 + edges.bias[1] < 0 || v2 + edges.bias[2] < 0) continue;
            }
            coverage |= 1u << s;
            const double l0 = v0 * edges.inverseArea, l1 = v1 * edges.inverseArea;
            const double l2 = 1.0 - l0 - l1;
            const double z = l0 * edges.depth[0] + l1 * edges.depth[1] + l2 * edges.depth[2];
            depths[s] = static_cast<float>(std::clamp(z, 0.0, 1.0));
        }
        if (coverage == 0) continue;
        stats.samplesCovered += static_cast<std::uint64_t>(countSamples(coverage));
        const std::uint32_t passed = depthTestSamples(target, x, y, coverage, depths, state);
        pending.passed[firstLane + corner] = passed;
        if (passed != 0) live |= 1u << corner;
        else ++stats.fragmentsDepthRejected;
    }
    return live;
}

// Hidden-surface removal within a frame: opaque draws (Replace, depth test and write, a shader
// that never discards, one sample per pixel) are held back and merged at the frame's end, tile
// by tile: first every triangle's depth test and depth write, remembering which triangle each
// pixel's last passing fragment came from; then each of those fragments shaded, once. That is
// the picture of drawing them one by one (the last fragment to pass the LESS test is the one
// whose colour stays, and a fragment's shader inputs depend only on its triangle and its quad,
// fragment_quad.hpp), without shading the fragments a later one covers.
constexpr std::size_t kMaxHeldBackDraw = std::size_t{1} << 16;        // triangles; larger draws are drawn at once
constexpr std::size_t kMaxHeldBackTriangles = std::size_t{1} << 17;   // per flush: bounds the copies' memory
constexpr std::uint32_t kNoWinner = 0xffffffffu;

struct HeldBackDraw {
    DrawState state;
};

class TiledBackend final : public RasterBackend {
public:
    const char* name() const override { return "tiled"; }

    RasterStatistics drawTriangles(std::span<const ScreenTriangle> triangles, const DrawState& state,
                                   Framebuffer& target) override;
    RasterStatistics drawLines(std::span<const ScreenLine> lines, const DrawState& state, Framebuffer& target) override {
        RasterStatistics stats = flushHeldBack(target);
        return stats += RasterBackend::drawLines(lines, state, target);
    }
    RasterStatistics drawPoints(std::span<const ScreenVertex> points, const DrawState& state,
                                Framebuffer& target) override {
        RasterStatistics stats = flushHeldBack(target);
        return stats += RasterBackend::drawPoints(points, state, target);
    }
    void beginFrame(Framebuffer&) override { inFrame_ = true; }
    RasterStatistics endFrame(Framebuffer& target) override {
        RasterStatistics stats = flushHeldBack(target);
        inFrame_ = false;
        return stats;
    }

private:
    bool canHoldBack(const DrawState& state, const Framebuffer& target, std::size_t count) const;
    // Sets up, bins and draws `triangles`; `stateOf(i)` is triangle i's state, and hiding
    // surfaces says whether to shade only the visible fragments.
    template <typename StateOf>
    RasterStatistics drawChunks(std::span<const ScreenTriangle> triangles, const StateOf& stateOf, bool hideSurfaces,
                                Framebuffer& target);
    RasterStatistics flushHeldBack(Framebuffer& target);
    void setUpChunk(std::span<const ScreenTriangle> chunk);
    void binChunk(std::size_t count, const TileGrid& grid);
    void drawTile(int tile, std::span<const ScreenTriangle> chunk, const TileGrid& grid, const DrawState& state,
                  Framebuffer& target, RasterStatistics& stats) const;
    template <typename StateOf>
    void drawTileHidingSurfaces(int tile, std::span<const ScreenTriangle> chunk, const StateOf& stateOf,
                                const TileGrid& grid, Framebuffer& target, RasterStatistics& stats) const;

    // Reused from call to call: no allocation per triangle once they have grown.
    // Huge pages (image/huge_page_allocator.hpp): a large draw's setups are tens of megabytes,
    // which a one-shot render would otherwise first touch 4 KiB page by page.
    std::vector<TriangleSetup, HugePageAllocator<TriangleSetup>> setups_;
    std::vector<std::vector<std::uint32_t>> bins_;  // [slice · tiles + tile]: indices into the chunk
    std::vector<RasterStatistics> tileStatistics_;
    // The frame's held-back draws (hidden-surface removal), in submission order.
    bool inFrame_ = false;
    std::vector<ScreenTriangle, HugePageAllocator<ScreenTriangle>> heldTriangles_;
    std::vector<std::uint32_t> heldDrawOf_;  // per held triangle: its index in heldDraws_
    std::vector<HeldBackDraw> heldDraws_;
};

void TiledBackend::setUpChunk(std::span<const ScreenTriangle> chunk) {
    setups_.resize(chunk.size());
    parallelForRange(chunk.size(), kSetupGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i != end; ++i) setups_[i] = setupTriangle(chunk[i]);
    });
}

// Each slice of the chunk appends its triangles, in order, to its own list per tile; a tile
// then reads slice 0's list, slice 1's, …: submission order, whatever ran where.
void TiledBackend::binChunk(std::size_t count, const TileGrid& grid) {
    const int tiles = grid.count();
    bins_.resize(static_cast<std::size_t>(kBinningSlices) * tiles);
    const PixelRect image{0, 0, grid.width - 1, grid.height - 1};
    tbb::parallel_for(0, kBinningSlices, [&](int slice) {
        std::vector<std::uint32_t>* bins = &bins_[static_cast<std::size_t>(slice) * tiles];
        for (int t = 0; t < tiles; ++t) bins[t].clear();
        std::size_t begin = count * slice / kBinningSlices, end = count * (slice + 1) / kBinningSlices;
        for (std::size_t i = begin; i < end; ++i) {
            const TriangleSetup& s = setups_[i];
            if (s.doubleArea == 0) continue;
            PixelRect box = intersect({s.minX, s.minY, s.maxX, s.maxY}, image);
            if (box.empty()) continue;
            for (int ty = grid.rowOf(box.y0); ty <= grid.rowOf(box.y1); ++ty)
                for (int tx = grid.columnOf(box.x0); tx <= grid.columnOf(box.x1); ++tx)
                    bins[ty * grid.columns + tx].push_back(static_cast<std::uint32_t>(i));
        }
    });
}

// Writes one shaded fragment to its pixel's only sample (writeSamples for one sample per pixel).
inline void writeOneSample(Framebuffer& target, int x, int y, float depth, const Vec4f& color, const DrawState& state) {
    Vec4f& dst = *target.colorSamples(x, y);
    if (state.blend == BlendMode::AlphaOver) {
        // Straight-alpha "over" (Porter & Duff 1984), as writeSamples computes it.
        const float a = color.w;
        dst = Vec4f{color.x * a + dst.x * (1 - a), color.y * a + dst.y * (1 - a), color.z * a + dst.z * (1 - a),
                    a + dst.w * (1 - a)};
    } else if (state.blend == BlendMode::Add) {
        dst = dst + color;
    } else {
        dst = color;
    }
    if (state.depthWrite) *target.depthSamples(x, y) = depth;
}

// Interpolates and shades the batch and merges its live lanes into the framebuffer.
void flushBatch(PendingBatch& pending, const DrawState& state, Framebuffer& target, RasterStatistics& stats) {
    FragmentBatch& batch = pending.batch;
    if (batch.quadCount == 0) return;
    pending.output.discardMask = 0;
    interpolateFragmentBatch(batch, *pending.setup);
    if (state.measureTimes) {
        auto start = StageClock::now();
        state.shader->shade(batch, pending.output);
        stats.times.shadeMs += millisecondsSince(start);
    } else {
        state.shader->shade(batch, pending.output);
    }
    const std::uint32_t written = batch.liveMask & ~pending.output.discardMask;
    stats.fragmentsShaded += static_cast<std::uint64_t>(std::popcount(batch.liveMask));
    stats.fragmentsDiscarded += static_cast<std::uint64_t>(std::popcount(batch.liveMask & pending.output.discardMask));
    if (target.samplesPerPixel() == 1) {
        stats.samplesPassedDepth += static_cast<std::uint64_t>(std::popcount(written));
        for (std::uint32_t live = written; live != 0; live &= live - 1) {
            const int lane = std::countr_zero(live);
            writeOneSample(target, batch.laneX(lane), batch.laneY(lane), pending.depths[lane][0],
                           pending.output.colorOf(lane), state);
        }
    } else {
        for (std::uint32_t live = written; live != 0; live &= live - 1) {
            const int lane = std::countr_zero(live);
            stats.samplesPassedDepth += static_cast<std::uint64_t>(countSamples(pending.passed[lane]));
            writeSamples(target, batch.laneX(lane), batch.laneY(lane), pending.passed[lane], pending.depths[lane],
                         pending.output.colorOf(lane), state);
        }
    }
    batch.quadCount = 0;
    batch.liveMask = 0;
}

// Appends the quad of `pending` whose top-left pixel is (qx, qy), flushing a full batch.
inline void appendQuad(PendingBatch& pending, int qx, int qy, std::uint32_t live, const DrawState& state,
                       Framebuffer& target, RasterStatistics& stats) {
    appendFragmentQuad(pending.batch, qx, qy + 1, live);
    if (pending.batch.quadCount == kMaxBatchQuads) flushBatch(pending, state, target, stats);
}

// One sample per pixel: the 8×8 block's coverage, depth and depth test at once
// (block_coverage.hpp), then its quads into the batch. `block` is the part of the block at
// (bx, by) to draw.
void drawBlockOneSample(const BlockTriangle& triangle, int bx, int by, const PixelRect& block, BlockCoverage coverage,
                        const DrawState& state, Framebuffer& target, PendingBatch& pending, RasterStatistics& stats) {
    const BlockQuery query = blockQuery(bx, by, block, coverage, state.depthTest, target);
    BlockFragments fragments;
    rasterizeBlock(triangle, query, fragments);
    stats.samplesCovered += static_cast<std::uint64_t>(std::popcount(fragments.covered));
    stats.fragmentsDepthRejected += static_cast<std::uint64_t>(std::popcount(fragments.covered & ~fragments.passed));
    if (fragments.passed == 0) return;
    // Quad (i, j) covers block rows 2j (its lanes 2, 3) and 2j + 1 (lanes 0, 1).
    for (int j = 0; j < kBlockSize / 2; ++j) {
        const int upper = 2 * j * kBlockSize, lower = upper + kBlockSize;
        if (((fragments.passed >> upper) & 0xffffu) == 0) continue;
        for (int i = 0; i < kBlockSize / 2; ++i) {
            const std::uint32_t live = static_cast<std::uint32_t>((fragments.passed >> (lower + 2 * i)) & 3u) |
                                       static_cast<std::uint32_t>(((fragments.passed >> (upper + 2 * i)) & 3u) << 2);
            if (live == 0) continue;
            const int first = pending.batch.quadCount * kQuadLanes;
            pending.depths[first][0] = fragments.depth[lower + 2 * i];
            pending.depths[first + 1][0] = fragments.depth[lower + 2 * i + 1];
            pending.depths[first + 2][0] = fragments.depth[upper + 2 * i];
            pending.depths[first + 3][0] = fragments.depth[upper + 2 * i + 1];
            appendQuad(pending, bx + 2 * i, by + 2 * j, live, state, target, stats);
        }
    }
}

void TiledBackend::drawTile(int tile, std::span<const ScreenTriangle> chunk, const TileGrid& grid,
                            const DrawState& state, Framebuffer& target, RasterStatistics& stats) const {
    const auto pattern = samplePattern(target.samplesPerPixel());
    const SampleBounds bounds(pattern);
    const PixelRect tileRect = grid.rect(tile);
    const PixelRect drawable = intersect(tileRect, {0, 0, grid.width - 1, grid.height - 1});
    const int tiles = grid.count();
    const VaryingMask varyings = state.shader->varyingsRead();
    PendingBatch pending;

    for (int slice = 0; slice < kBinningSlices; ++slice) {
        for (std::uint32_t index : bins_[static_cast<std::size_t>(slice) * tiles + tile]) {
            const TriangleSetup& setup = setups_[index];
            const ScreenTriangle& triangle = chunk[index];
            const PixelRect box = intersect({setup.minX, setup.minY, setup.maxX, setup.maxY}, drawable);
            if (box.empty()) continue;
            const bool oneSample = pattern.size() == 1;
            const QuadEdges edges(setup, pattern);
            const BlockTriangle blockTriangle(setup);
            beginFragmentBatch(pending.batch, triangle, state.textureLod, varyings);
            pending.setup = &setup;
            forEachBlock(setup, tileRect, box, bounds, [&](int bx, int by, const PixelRect& block, BlockCoverage coverage) {
                if (oneSample) {
                    drawBlockOneSample(blockTriangle, bx, by, block, coverage, state, target, pending, stats);
                    return;
                }
                // Quads: top-left pixel (qx, qy); lane 0 is its lower-left pixel (qx, qy + 1).
                const bool full = coverage == BlockCoverage::Full;
                for (int qy = by; qy < by + kBlockSize; qy += 2) {
                    if (qy + 1 < block.y0 || qy > block.y1) continue;
                    for (int qx = bx; qx < bx + kBlockSize; qx += 2) {
                        if (qx + 1 < block.x0 || qx > block.x1) continue;
                        std::uint32_t live = rasterizeQuad(edges, qx, qy, block, full, target, state, pending, stats);
                        if (live != 0) appendQuad(pending, qx, qy, live, state, target, stats);
                    }
                }
            });
            flushBatch(pending, state, target, stats);
        }
    }
}

template <typename StateOf>
void TiledBackend::drawTileHidingSurfaces(int tile, std::span<const ScreenTriangle> chunk, const StateOf& stateOf,
                                          const TileGrid& grid, Framebuffer& target, RasterStatistics& stats) const {
    const SampleBounds bounds(samplePattern(1));
    const PixelRect tileRect = grid.rect(tile);
    const PixelRect drawable = intersect(tileRect, {0, 0, grid.width - 1, grid.height - 1});
    const int tiles = grid.count();
    bool anyTriangle = false;
    for (int slice = 0; slice < kBinningSlices && !anyTriangle; ++slice)
        anyTriangle = !bins_[static_cast<std::size_t>(slice) * tiles + tile].empty();
    if (!anyTriangle) return;
    // Per pixel of the tile: the chunk index of the triangle whose fragment passed last.
    std::uint32_t winners[kTileSize * kTileSize];
    std::fill(std::begin(winners), std::end(winners), kNoWinner);
    BlockFragments fragments;
    std::uint64_t passed = 0;

    // Depth first: every triangle's depth test and depth write, in submission order.
    for (int slice = 0; slice < kBinningSlices; ++slice) {
        for (std::uint32_t index : bins_[static_cast<std::size_t>(slice) * tiles + tile]) {
            const TriangleSetup& setup = setups_[index];
            const PixelRect box = intersect({setup.minX, setup.minY, setup.maxX, setup.maxY}, drawable);
            if (box.empty()) continue;
            const BlockTriangle blockTriangle(setup);
            // A triangle that covers the tile's whole part of its box (a large one) in one go.
            const BlockCoverage whole = classifyBlock(setup, box, bounds);
            if (whole == BlockCoverage::None) continue;
            if (whole == BlockCoverage::Full) {
                CoveredRect rect;
                rect.x0 = box.x0;
                rect.y0 = box.y0;
                rect.x1 = box.x1;
                rect.y1 = box.y1;
                rect.depth = target.depthSamples(0, 0);
                rect.depthStride = target.width();
                rect.winners = &winners[(box.y0 - tileRect.y0) * kTileSize + (box.x0 - tileRect.x0)];
                rect.winnerStride = kTileSize;
                rect.winner = index;
                const std::uint64_t area = static_cast<std::uint64_t>(box.x1 - box.x0 + 1) * (box.y1 - box.y0 + 1);
                const std::uint64_t passedHere = testAndWriteCoveredRect(blockTriangle, rect);
                stats.samplesCovered += area;
                stats.fragmentsDepthRejected += area - passedHere;
                passed += passedHere;
                continue;
            }
            forEachBlock(setup, tileRect, box, bounds, [&](int bx, int by, const PixelRect& block, BlockCoverage coverage) {
                BlockQuery query = blockQuery(bx, by, block, coverage, true, target);
                query.writeDepth = true;
                query.winners = &winners[(by - tileRect.y0) * kTileSize + (bx - tileRect.x0)];
                query.winnerStride = kTileSize;
                query.winner = index;
                rasterizeBlock(blockTriangle, query, fragments);
                stats.samplesCovered += static_cast<std::uint64_t>(std::popcount(fragments.covered));
                stats.fragmentsDepthRejected += static_cast<std::uint64_t>(std::popcount(fragments.covered & ~fragments.passed));
                passed += static_cast<std::uint64_t>(std::popcount(fragments.passed));
            });
        }
    }

    // Then each visible fragment shaded once, quad by quad, batched by triangle; the depth is
    // already written.
    const std::uint64_t shadedBefore = stats.fragmentsShaded;
    PendingBatch pending;
    std::uint32_t current = kNoWinner;
    DrawState shading;
    for (int qy = tileRect.y0; qy < tileRect.y1; qy += 2) {
        const std::uint32_t* upperRow = &winners[(qy - tileRect.y0) * kTileSize];
        const std::uint32_t* lowerRow = upperRow + kTileSize;
        for (int column = 0; column < kTileSize; column += 2) {
            // Lanes 0, 1: the lower row (qy + 1); lanes 2, 3: the upper row (fragment_batch.hpp).
            const std::uint32_t ids[kQuadLanes] = {lowerRow[column], lowerRow[column + 1], upperRow[column],
                                                   upperRow[column + 1]};
            std::uint32_t remaining = 0;
            for (int lane = 0; lane < kQuadLanes; ++lane) remaining |= ids[lane] != kNoWinner ? 1u << lane : 0u;
            while (remaining != 0) {
                const std::uint32_t id = ids[std::countr_zero(remaining)];
                std::uint32_t live = 0;
                for (int lane = 0; lane < kQuadLanes; ++lane) live |= ids[lane] == id ? 1u << lane : 0u;
                remaining &= ~live;
                if (id != current) {
                    flushBatch(pending, shading, target, stats);
                    current = id;
                    shading = stateOf(id);
                    shading.depthWrite = false;
                    beginFragmentBatch(pending.batch, chunk[id], shading.textureLod, shading.shader->varyingsRead());
                    pending.setup = &setups_[id];
                }
                appendQuad(pending, tileRect.x0 + column, qy, live, shading, target, stats);
            }
        }
    }
    flushBatch(pending, shading, target, stats);
    stats.fragmentsHidden += passed - (stats.fragmentsShaded - shadedBefore);
}

template <typename StateOf>
RasterStatistics TiledBackend::drawChunks(std::span<const ScreenTriangle> triangles, const StateOf& stateOf,
                                          bool hideSurfaces, Framebuffer& target) {
    RasterStatistics total;
    const TileGrid grid(target.width(), target.height());
    const bool measureTimes = !triangles.empty() && stateOf(0).measureTimes;
    tileStatistics_.assign(static_cast<std::size_t>(grid.count()), RasterStatistics{});
    // Held-back draws in one chunk (at most kMaxHeldBackTriangles): each chunk is a pass of
    // depth, then shading, over every tile.
    const std::size_t chunkSize = hideSurfaces ? kMaxHeldBackTriangles : kTrianglesPerChunk;
    for (std::size_t first = 0; first < triangles.size(); first += chunkSize) {
        std::span<const ScreenTriangle> chunk = triangles.subspan(first, std::min(chunkSize, triangles.size() - first));
        auto start = StageClock::now();
        setUpChunk(chunk);
        auto binStart = StageClock::now();
        binChunk(chunk.size(), grid);
        auto rasterStart = StageClock::now();
        // Counted once per triangle, not per tile, as the reference back end counts.
        for (const TriangleSetup& s : setups_) total.trianglesRasterized += s.doubleArea != 0 ? 1 : 0;
        const auto chunkStateOf = [&](std::uint32_t index) -> const DrawState& { return stateOf(first + index); };
        tbb::parallel_for(0, grid.count(), [&](int tile) {
            RasterStatistics& stats = tileStatistics_[static_cast<std::size_t>(tile)];
            if (hideSurfaces) drawTileHidingSurfaces(tile, chunk, chunkStateOf, grid, target, stats);
            else drawTile(tile, chunk, grid, stateOf(first), target, stats);
        });
        if (measureTimes) {
            total.times.setupMs += millisecondsBetween(start, binStart);
            total.times.binMs += millisecondsBetween(binStart, rasterStart);
            total.times.rasterMs += millisecondsSince(rasterStart);
        }
    }
    for (const RasterStatistics& s : tileStatistics_) total += s;
    return total;
}

bool TiledBackend::canHoldBack(const DrawState& state, const Framebuffer& target, std::size_t count) const {
    return inFrame_ && target.samplesPerPixel() == 1 && state.depthTest && state.depthWrite &&
           state.blend == BlendMode::Replace && !state.shader->mayDiscard() && count <= kMaxHeldBackDraw &&
           heldTriangles_.size() + count <= kMaxHeldBackTriangles;
}

RasterStatistics TiledBackend::flushHeldBack(Framebuffer& target) {
    if (heldTriangles_.empty()) return {};
    const auto stateOf = [&](std::size_t i) -> const DrawState& { return heldDraws_[heldDrawOf_[i]].state; };
    RasterStatistics stats = drawChunks(heldTriangles_, stateOf, true, target);
    heldTriangles_.clear();
    heldDrawOf_.clear();
    heldDraws_.clear();
    return stats;
}

RasterStatistics TiledBackend::drawTriangles(std::span<const ScreenTriangle> triangles, const DrawState& state,
                                             Framebuffer& target) {
    if (triangles.empty()) return {};
    if (canHoldBack(state, target, triangles.size())) {
        heldDraws_.push_back({state});
        heldTriangles_.insert(heldTriangles_.end(), triangles.begin(), triangles.end());
        heldDrawOf_.resize(heldTriangles_.size(), static_cast<std::uint32_t>(heldDraws_.size() - 1));
        return {};
    }
    // Anything held back is earlier in submission order.
    RasterStatistics stats = flushHeldBack(target);
    return stats += drawChunks(triangles, [&](std::size_t) -> const DrawState& { return state; }, false, target);
}

}  // namespace

std::unique_ptr<RasterBackend> makeTiledBackend() { return std::make_unique<TiledBackend>(); }

}  // namespace rasterpipe
