// Stages 4–6 and back-face culling for one triangle, through the named stages
// (clipToFrustum, divideByW, mapNdcToScreen, triangulatePolygon, classifyFacing): what the
// stepwise front end runs for every triangle and the fused one (fused_front_end.hpp) for
// every triangle it cannot trivially accept or reject. Also the loop that runs a per-triangle
// function over a mesh in parallel pieces and gathers their screen triangles in order.
//
// Implements: the per-triangle half of renderScene's front end, counts included.
// Does not implement: the vertex stages (render.cpp, fused_front_end.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <rasterpipe/image/huge_page_allocator.hpp>
#include <rasterpipe/parallel/parallel_for.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/pipeline_observer.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/pipeline/render.hpp>

namespace rasterpipe {

// The fan pieces of one triangle, kept from triangle to triangle by the loop that runs the
// stages: 2 KB of screen vertices, which made and cleared per triangle cost more than the
// stages' arithmetic. (The stages' own outputs stay return values, so that a breakpoint on a
// stage and `finish` show what it produced: docs/debugging.md.)
struct TriangleStagesScratch {
    std::array<ScreenTriangle, kMaxPolygonTriangles> pieces;
};

// Stages 4–6 and culling of triangle `primitiveIndex`, already assembled: its screen pieces go
// to `out`, its fate to `counts` (all but trianglesSubmitted, which the caller counts).
void runTriangleStages(std::uint32_t primitiveIndex, const ClipSpaceTriangle& triangle, bool mirrored,
                       const Viewport& viewport, bool doubleSided, std::vector<ScreenTriangle>& out,
                       PipelineCounts& counts, PipelineObserver* observer, TriangleStagesScratch& scratch);

// The screen triangles of a draw: huge pages (image/huge_page_allocator.hpp), kept for the next
// frame, because a large mesh's draw is tens of megabytes, first touched once per render.
using ScreenTriangleList = std::vector<ScreenTriangle, HugePageAllocator<ScreenTriangle>>;

// Triangles per task of the parallel front end.
inline constexpr std::size_t kTrianglesPerTask = 2048;

// One task's output, kept from instance to instance so that its vector keeps its capacity.
struct TriangleStagesPiece {
    std::vector<ScreenTriangle> triangles;
    PipelineCounts counts;
};

// Runs perTriangle(i, out, counts, scratch) for every triangle i < triangleCount in pieces
// of kTrianglesPerTask, in parallel, and appends the pieces' triangles to `out` in triangle
// order (so the draw order, and with it the picture, does not depend on the threads).
template <class PerTriangle>
void runTrianglesInPieces(std::size_t triangleCount, std::vector<TriangleStagesPiece>& pieces,
                          ScreenTriangleList& out, PipelineCounts& counts, PerTriangle&& perTriangle) {
    if (triangleCount <= kTrianglesPerTask) {
        auto scratch = std::make_unique<TriangleStagesScratch>();
        if (pieces.empty()) pieces.resize(1);
        pieces[0].triangles.clear();
        for (std::size_t i = 0; i < triangleCount; ++i) perTriangle(i, pieces[0].triangles, counts, *scratch);
        out.insert(out.end(), pieces[0].triangles.begin(), pieces[0].triangles.end());
        return;
    }
    const std::size_t pieceCount = (triangleCount + kTrianglesPerTask - 1) / kTrianglesPerTask;
    if (pieces.size() < pieceCount) pieces.resize(pieceCount);
    parallelForRange(pieceCount, 1, [&](std::size_t begin, std::size_t end) {
        auto scratch = std::make_unique<TriangleStagesScratch>();
        for (std::size_t p = begin; p < end; ++p) {
            TriangleStagesPiece& piece = pieces[p];
            piece.triangles.clear();
            piece.counts = {};
            const std::size_t last = std::min(triangleCount, (p + 1) * kTrianglesPerTask);
            for (std::size_t i = p * kTrianglesPerTask; i < last; ++i)
                perTriangle(i, piece.triangles, piece.counts, *scratch);
        }
    });
    std::size_t total = out.size();
    for (std::size_t p = 0; p < pieceCount; ++p) total += pieces[p].triangles.size();
    out.reserve(total);
    for (std::size_t p = 0; p < pieceCount; ++p) {
        out.insert(out.end(), pieces[p].triangles.begin(), pieces[p].triangles.end());
        counts.addFrontEnd(pieces[p].counts);
    }
}

}  // namespace rasterpipe
