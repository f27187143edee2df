// interpolateBatchVaryings (batch_interpolation.hpp), compiled once per instruction set by
// Highway's foreach_target.h and chosen at run time (HWY_DYNAMIC_DISPATCH).
#include <rasterpipe/raster/batch_interpolation.hpp>

#include <bit>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/raster/batch_interpolation.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace rasterpipe {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

void InterpolateBatchVaryings(FragmentBatch& batch, const TriangleSetup& setup) {
    const hn::CappedTag<double, kMaxBatchLanes> d;
    const hn::Rebind<float, decltype(d)> df;
    const int lanes = static_cast<int>(hn::Lanes(d));
    const int laneCount = batch.laneCount();

    // Each lane's pixel, as doubles (exact); lanes past the batch's last quad are computed
    // and ignored, so they get a harmless position.
    alignas(64) double pixelX[kMaxBatchLanes] = {}, pixelY[kMaxBatchLanes] = {};
    for (int lane = 0; lane < laneCount; ++lane) {
        pixelX[lane] = static_cast<double>(batch.laneX(lane));
        pixelY[lane] = static_cast<double>(batch.laneY(lane));
    }
    alignas(64) double weight0[kMaxBatchLanes], weight1[kMaxBatchLanes], weight2[kMaxBatchLanes];
    const auto one = hn::Set(d, 1.0), half = hn::Set(d, 0.5);
    const auto originX = hn::Set(d, setup.attributeOrigin.x), originY = hn::Set(d, setup.attributeOrigin.y);
    const auto dLambda0X = hn::Set(d, setup.dLambda0.x), dLambda0Y = hn::Set(d, setup.dLambda0.y);
    const auto dLambda1X = hn::Set(d, setup.dLambda1.x), dLambda1Y = hn::Set(d, setup.dLambda1.y);
    const auto inverseW0 = hn::Set(d, setup.vertices[0].inverseW);
    const auto inverseW1 = hn::Set(d, setup.vertices[1].inverseW);
    const auto inverseW2 = hn::Set(d, setup.vertices[2].inverseW);
    for (int l = 0; l < laneCount; l += lanes) {
        // attributeBarycentricsAt at the pixel centre (x + 0.5, y + 0.5).
        const auto dx = hn::Sub(hn::Add(hn::Load(d, pixelX + l), half), originX);
        const auto dy = hn::Sub(hn::Add(hn::Load(d, pixelY + l), half), originY);
        const auto lambda0 = hn::Add(one, hn::Add(hn::Mul(dLambda0X, dx), hn::Mul(dLambda0Y, dy)));
        const auto lambda1 = hn::Add(hn::Mul(dLambda1X, dx), hn::Mul(dLambda1Y, dy));
        const auto lambda2 = hn::Sub(hn::Sub(one, lambda0), lambda1);
        // interpolateVaryings' weights.
        const auto q0 = hn::Mul(lambda0, inverseW0), q1 = hn::Mul(lambda1, inverseW1), q2 = hn::Mul(lambda2, inverseW2);
        const auto inverse = hn::Div(one, hn::Add(hn::Add(q0, q1), q2));
        hn::Store(hn::Mul(q0, inverse), d, weight0 + l);
        hn::Store(hn::Mul(q1, inverse), d, weight1 + l);
        hn::Store(hn::Mul(q2, inverse), d, weight2 + l);
    }
    const auto& a = setup.vertices[0].varyings.values;
    const auto& b = setup.vertices[1].varyings.values;
    const auto& c = setup.vertices[2].varyings.values;
    for (VaryingMask m = batch.varyingMask; m != 0; m &= m - 1) {
        const int slot = std::countr_zero(m);
        const auto s = static_cast<std::size_t>(slot);
        const auto va = hn::Set(d, a[s]), vb = hn::Set(d, b[s]), vc = hn::Set(d, c[s]);
        float* out = batch.varyings[slot];
        for (int l = 0; l < laneCount; l += lanes) {
            const auto value = hn::Add(hn::Add(hn::Mul(hn::Load(d, weight0 + l), va), hn::Mul(hn::Load(d, weight1 + l), vb)),
                                       hn::Mul(hn::Load(d, weight2 + l), vc));
            hn::StoreU(hn::DemoteTo(df, value), df, out + l);
        }
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace rasterpipe
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace rasterpipe {

HWY_EXPORT(InterpolateBatchVaryings);

void interpolateBatchVaryings(FragmentBatch& batch, const TriangleSetup& setup) {
    HWY_DYNAMIC_DISPATCH(InterpolateBatchVaryings)(batch, setup);
}

}  // namespace rasterpipe
#endif
