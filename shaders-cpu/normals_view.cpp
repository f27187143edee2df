#include "base_color.hpp"
#include "debug_views.hpp"
#include "surface_normal.hpp"

namespace rasterpipe {

VaryingMask NormalsView::varyingsRead() const {
    return materialVaryingsRead(material_) | surfaceNormalVaryingsRead(material_);
}

void NormalsView::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    Vec3f normals[kMaxBatchLanes];
    shadingNormals(material_, batch, normals);
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f) {
        if (raw_) return Vec4f{normals[lane], 1.0f};
        return Vec4f{linearForDisplay(normals[lane] * 0.5f + Vec3f{0.5f, 0.5f, 0.5f}), 1.0f};
    });
}

}  // namespace rasterpipe
