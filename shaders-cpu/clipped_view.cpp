#include <rasterpipe/pipeline/primitive_assembly.hpp>

#include "debug_views.hpp"

namespace rasterpipe {

void ClippedView::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    shaded_.shade(batch, out);
    if (!batch.triangle || batch.triangle->planesCut == 0) return;
    for (int lane = 0; lane < batch.laneCount(); ++lane) {
        if (!batch.isLive(lane) || ((out.discardMask >> lane) & 1u)) continue;
        const Vec3f p{batch.varyings[kVaryingEyePositionX][lane], batch.varyings[kVaryingEyePositionY][lane],
                      batch.varyings[kVaryingEyePositionZ][lane]};
        out.setColor(lane, Vec4f{kClippedHighlight * headLight(batch.faceNormal, p), out.color[3][lane]});
    }
}

}  // namespace rasterpipe
