// Coverage, depth and the early depth test of one 8×8 block of pixels for one triangle, at one
// sample per pixel (the pixel centre), vectorized across the pixels of a row with Google
// Highway and dispatched at run time to the widest instruction set the machine has (SSE4,
// AVX2 or AVX-512: one binary for all of them).
//
// Exactness: the same values as coversPoint, barycentricAt and interpolateDepth
// (triangle_setup.hpp), to the bit. The edge functions are exact integers below 2^47
// (fixed_point.hpp) held in doubles, so stepping them by additions is exact; the barycentrics
// and the depth take the same IEEE operations in the same order as the scalar functions (the
// build forbids contracting a·b + c into a fused multiply-add, CMakeLists.txt), and every
// lane of a SIMD operation rounds as the scalar operation does.
//
// Implements: the top-left fill rule at pixel centres, screen-linear depth clamped to [0, 1]
// and rounded to float, the LESS test against the stored depth (or none), for the pixels of
// a rectangle inside the block.
// With BlockQuery::writeDepth, also the depth write and the record of which triangle each
// pixel's last passing fragment belongs to (for shading only the visible fragments).
// Does not implement: multisampling (the tiled back end walks 2×2 quads sample by sample for
// that), writing colour (the output merger does, after shading).
#pragma once

#include <cstdint>

#include <rasterpipe/raster/triangle_setup.hpp>

namespace rasterpipe {

inline constexpr int kBlockSize = 8;  // pixels per side; bit r·8 + c of a block mask is row r, column c
inline constexpr int kBlockPixels = kBlockSize * kBlockSize;

// A triangle's edge functions and depth plane as doubles, made once per triangle.
struct BlockTriangle {
    double stepX[3] = {}, stepY[3] = {};  // edge value change per pixel step right and down
    double bias[3] = {};                  // the fill rule's 0 or −1 (triangle_setup.hpp)
    double inverseArea = 0;               // 1 / doubleArea, as barycentricAt takes it
    double depth[3] = {};                 // the vertices' screen depth
    const TriangleSetup* setup = nullptr;

    explicit BlockTriangle(const TriangleSetup& s);
};

// Which pixels of the block to consider, and the depth buffer to test against.
struct BlockQuery {
    int x = 0, y = 0;              // the block's top-left pixel (y may be −1: odd image heights)
    int rowBegin = 0, rowEnd = 0;  // rows [rowBegin, rowEnd) of the block …
    std::uint8_t columns = 0;      // … and the columns whose bit is set (bit c: column c)
    bool fullyCovered = false;     // every pixel considered is inside: skip the edge tests
    bool depthTest = true;         // LESS against `depth`; otherwise every covered pixel passes
    float* depth = nullptr;        // the depth buffer (one sample per pixel), row 0 at the top
    int depthStride = 0;           // floats per row of `depth`
    // Hidden-surface removal (tiled_backend.cpp): when set, each pixel that passes writes its
    // depth to `depth` and `winner` to winners[r · winnerStride + c] (row r, column c of the
    // block), so that the last fragment to pass is known before anything is shaded.
    bool writeDepth = false;
    std::uint32_t* winners = nullptr;
    int winnerStride = 0;
    std::uint32_t winner = 0;
};

struct BlockFragments {
    std::uint64_t covered = 0;  // bit r·8 + c: the pixel's centre is inside the triangle
    std::uint64_t passed = 0;   // … and its depth passed the test
    alignas(64) float depth[kBlockPixels];  // the depth of every covered pixel
};

// Fills `out` for the pixels `query` names.
void rasterizeBlock(const BlockTriangle& triangle, const BlockQuery& query, BlockFragments& out);

// A rectangle of pixels that the triangle covers entirely (every pixel centre inside, by the
// fill rule), for hidden-surface removal: each pixel whose depth passes the LESS test gets its
// depth written and `winner` recorded, as with BlockQuery::writeDepth, without the per-block
// masks. For the common case of a triangle that covers a whole tile.
struct CoveredRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // pixels, inclusive, inside the image
    float* depth = nullptr;                // the depth buffer (one sample per pixel)
    int depthStride = 0;
    std::uint32_t* winners = nullptr;      // winners[(y − y0) · winnerStride + (x − x0)]
    int winnerStride = 0;
    std::uint32_t winner = 0;
};

// Returns the number of pixels that passed.
std::uint64_t testAndWriteCoveredRect(const BlockTriangle& triangle, const CoveredRect& rect);

}  // namespace rasterpipe
