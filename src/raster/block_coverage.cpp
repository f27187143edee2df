// rasterizeBlock (block_coverage.hpp), compiled once per instruction set by Highway's
// foreach_target.h and chosen at run time (HWY_DYNAMIC_DISPATCH).
#include <rasterpipe/raster/block_coverage.hpp>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/raster/block_coverage.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace rasterpipe {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

// barycentricAt and interpolateDepth on edge values v0, v1 (exact integers), operation for
// operation, clamped as std::clamp(z, 0, 1) does (z < 0 → 0, else 1 < z → 1, else z; keeps −0,
// unlike max), rounded to float: the one definition both kernels use.
template <class D, class V>
HWY_INLINE auto depthFromEdges(D d, V v0, V v1, const BlockTriangle& t) {
    const auto zero = hn::Zero(d), one = hn::Set(d, 1.0), inverseArea = hn::Set(d, t.inverseArea);
    const auto l0 = hn::Mul(v0, inverseArea), l1 = hn::Mul(v1, inverseArea);
    const auto l2 = hn::Sub(hn::Sub(one, l0), l1);
    auto z = hn::Add(hn::Add(hn::Mul(l0, hn::Set(d, t.depth[0])), hn::Mul(l1, hn::Set(d, t.depth[1]))),
                     hn::Mul(l2, hn::Set(d, t.depth[2])));
    z = hn::IfThenElse(hn::Lt(z, zero), zero, z);
    z = hn::IfThenElse(hn::Lt(one, z), one, z);
    return hn::DemoteTo(hn::Rebind<float, D>(), z);
}

void RasterizeBlock(const BlockTriangle& t, const BlockQuery& q, BlockFragments& out) {
    const hn::ScalableTag<double> d;
    const hn::Rebind<float, decltype(d)> df;  // as many floats as doubles: the depths
    const int lanes = static_cast<int>(hn::Lanes(d));

    // Edge values at the centre of the block's top-left pixel, exactly (int64, then a double
    // that holds it exactly); the pixel (c, r) adds c·stepX + r·stepY, exact too.
    const FixedPoint2 origin = samplePosition(q.x, q.y, 0, 0);
    double atOrigin[3];
    for (int i = 0; i < 3; ++i) atOrigin[i] = static_cast<double>(t.setup->edges[static_cast<std::size_t>(i)].evaluate(origin));

    const auto zero = hn::Zero(d);
    std::uint64_t covered = 0, passed = 0;
    alignas(64) float edgeRow[kBlockSize];  // a partial row's stored depths (never read past the image)

    for (int r = q.rowBegin; r < q.rowEnd; ++r) {
        const float* stored = nullptr;
        float* const row = q.depth + static_cast<std::ptrdiff_t>(q.y + r) * q.depthStride + q.x;
        if (q.depthTest) {
            if (q.columns == 0xff) {
                stored = row;
            } else {
                for (int c = 0; c < kBlockSize; ++c) edgeRow[c] = (q.columns >> c) & 1u ? row[c] : 0.0f;
                stored = edgeRow;
            }
        }
        const double rowOffset = static_cast<double>(r);
        for (int c0 = 0; c0 < kBlockSize; c0 += lanes) {
            const auto column = hn::Iota(d, static_cast<double>(c0));
            // Exact integers: e(c, r) = e(0, 0) + c·stepX + r·stepY.
            const auto v0 = hn::Add(hn::Set(d, atOrigin[0] + rowOffset * t.stepY[0]), hn::Mul(column, hn::Set(d, t.stepX[0])));
            const auto v1 = hn::Add(hn::Set(d, atOrigin[1] + rowOffset * t.stepY[1]), hn::Mul(column, hn::Set(d, t.stepX[1])));
            std::uint8_t coveredBits = 0xff;
            if (!q.fullyCovered) {
                const auto v2 = hn::Add(hn::Set(d, atOrigin[2] + rowOffset * t.stepY[2]), hn::Mul(column, hn::Set(d, t.stepX[2])));
                // coversPoint: outside when e + bias < 0 for any edge.
                const auto inside = hn::And(hn::And(hn::Ge(hn::Add(v0, hn::Set(d, t.bias[0])), zero),
                                                    hn::Ge(hn::Add(v1, hn::Set(d, t.bias[1])), zero)),
                                            hn::Ge(hn::Add(v2, hn::Set(d, t.bias[2])), zero));
                coveredBits = 0;
                hn::StoreMaskBits(d, inside, &coveredBits);
            }
            const auto zf = depthFromEdges(d, v0, v1, t);
            float* depthOut = &out.depth[r * kBlockSize + c0];
            hn::StoreU(zf, df, depthOut);
            std::uint8_t passedBits = coveredBits;
            if (q.depthTest) {
                passedBits = 0;
                hn::StoreMaskBits(df, hn::Lt(zf, hn::LoadU(df, stored + c0)), &passedBits);
                passedBits &= coveredBits;
            }
            if (q.writeDepth && passedBits != 0) {
                std::uint32_t* winnerRow = q.winners + static_cast<std::ptrdiff_t>(r) * q.winnerStride;
                if (q.columns == 0xff) {
                    // Inside the image: whole-vector masked stores are safe.
                    const auto write = hn::LoadMaskBits(df, &passedBits);
                    hn::BlendedStore(zf, write, df, row + c0);
                    const hn::Rebind<std::uint32_t, decltype(df)> du;
                    hn::BlendedStore(hn::Set(du, q.winner), hn::RebindMask(du, write), du, winnerRow + c0);
                } else {
                    for (int c = 0; c < lanes; ++c) {
                        if (!((passedBits >> c) & 1u) || !((q.columns >> (c0 + c)) & 1u)) continue;
                        row[c0 + c] = depthOut[c];
                        winnerRow[c0 + c] = q.winner;
                    }
                }
            }
            const int shift = r * kBlockSize + c0;
            const std::uint64_t laneMask = lanes >= 8 ? 0xffu : ((1u << lanes) - 1u);
            covered |= (static_cast<std::uint64_t>(coveredBits) & laneMask) << shift;
            passed |= (static_cast<std::uint64_t>(passedBits) & laneMask) << shift;
        }
    }
    // Only the columns asked for, in every row.
    const std::uint64_t columnMask = q.columns * 0x0101010101010101ull;
    out.covered = covered & columnMask;
    out.passed = passed & columnMask;
}

std::uint64_t TestAndWriteCoveredRect(const BlockTriangle& t, const CoveredRect& rect) {
    const hn::CappedTag<double, 8> d;
    const hn::Rebind<float, decltype(d)> df;
    const hn::Rebind<std::uint32_t, decltype(d)> du;
    const int lanes = static_cast<int>(hn::Lanes(d));
    const FixedPoint2 origin = samplePosition(rect.x0, rect.y0, 0, 0);
    double atOrigin[2];
    for (int i = 0; i < 2; ++i) atOrigin[i] = static_cast<double>(t.setup->edges[static_cast<std::size_t>(i)].evaluate(origin));
    const auto stepX0 = hn::Set(d, t.stepX[0]), stepX1 = hn::Set(d, t.stepX[1]);
    const auto winner = hn::Set(du, rect.winner);
    const int width = rect.x1 - rect.x0 + 1;
    std::uint64_t passed = 0;
    for (int r = 0; r <= rect.y1 - rect.y0; ++r) {
        float* row = rect.depth + static_cast<std::ptrdiff_t>(rect.y0 + r) * rect.depthStride + rect.x0;
        std::uint32_t* winnerRow = rect.winners + static_cast<std::ptrdiff_t>(r) * rect.winnerStride;
        const double rowOffset = static_cast<double>(r);
        const auto rowEdge0 = hn::Set(d, atOrigin[0] + rowOffset * t.stepY[0]);
        const auto rowEdge1 = hn::Set(d, atOrigin[1] + rowOffset * t.stepY[1]);
        int c0 = 0;
        for (; c0 < width; c0 += lanes) {
            // As RasterizeBlock, without the edge tests (every pixel is inside).
            const auto column = hn::Iota(d, static_cast<double>(c0));
            const auto zf = depthFromEdges(d, hn::Add(rowEdge0, hn::Mul(column, stepX0)),
                                           hn::Add(rowEdge1, hn::Mul(column, stepX1)), t);
            if (c0 + lanes <= width) {
                const auto pass = hn::Lt(zf, hn::LoadU(df, row + c0));
                hn::BlendedStore(zf, pass, df, row + c0);
                hn::BlendedStore(winner, hn::RebindMask(du, pass), du, winnerRow + c0);
                passed += hn::CountTrue(df, pass);
            } else {
                // The last, partial vector: lane by lane, so nothing past the rectangle is touched.
                alignas(32) float depths[8] = {};
                hn::StoreU(zf, df, depths);
                for (int c = 0; c < width - c0; ++c) {
                    if (!(depths[c] < row[c0 + c])) continue;
                    row[c0 + c] = depths[c];
                    winnerRow[c0 + c] = rect.winner;
                    ++passed;
                }
            }
        }
    }
    return passed;
}

}  // namespace HWY_NAMESPACE
}  // namespace rasterpipe
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace rasterpipe {

HWY_EXPORT(RasterizeBlock);
HWY_EXPORT(TestAndWriteCoveredRect);

BlockTriangle::BlockTriangle(const TriangleSetup& s) : setup(&s) {
    for (std::size_t i = 0; i < 3; ++i) {
        stepX[i] = static_cast<double>(s.edges[i].stepX * kSubpixelScale);
        stepY[i] = static_cast<double>(s.edges[i].stepY * kSubpixelScale);
        bias[i] = static_cast<double>(s.edges[i].bias);
        depth[i] = s.vertices[i].depth;
    }
    inverseArea = 1.0 / static_cast<double>(s.doubleArea);
}

void rasterizeBlock(const BlockTriangle& triangle, const BlockQuery& query, BlockFragments& out) {
    HWY_DYNAMIC_DISPATCH(RasterizeBlock)(triangle, query, out);
}

std::uint64_t testAndWriteCoveredRect(const BlockTriangle& triangle, const CoveredRect& rect) {
    return HWY_DYNAMIC_DISPATCH(TestAndWriteCoveredRect)(triangle, rect);
}

}  // namespace rasterpipe
#endif
