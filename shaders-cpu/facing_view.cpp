#include "base_color.hpp"
#include "debug_views.hpp"

namespace rasterpipe {

VaryingMask FacingView::varyingsRead() const { return materialVaryingsRead(material_) | kEyePositionVaryings; }

void FacingView::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    const Vec3f color = batch.frontFacing ? kFrontColor : kBackColor;
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f) {
        const Vec3f p{batch.varyings[kVaryingEyePositionX][lane], batch.varyings[kVaryingEyePositionY][lane],
                      batch.varyings[kVaryingEyePositionZ][lane]};
        return Vec4f{color * headLight(batch.faceNormal, p), 1.0f};
    });
}

}  // namespace rasterpipe
