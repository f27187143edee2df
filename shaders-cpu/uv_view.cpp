#include <cmath>

#include "base_color.hpp"
#include "debug_views.hpp"

namespace rasterpipe {

VaryingMask UvView::varyingsRead() const {
    return materialVaryingsRead(material_) | varyingBit(kVaryingTexcoordU) | varyingBit(kVaryingTexcoordV);
}

void UvView::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f) {
        const float u = batch.varyings[kVaryingTexcoordU][lane], v = batch.varyings[kVaryingTexcoordV][lane];
        const float fu = u - std::floor(u), fv = v - std::floor(v);
        return Vec4f{linearForDisplay(Vec3f{std::isfinite(fu) ? fu : 0, std::isfinite(fv) ? fv : 0, 0}), 1.0f};
    });
}

}  // namespace rasterpipe
