// Flat shading: Blinn-Phong with the face normal (classic_shaders.hpp).
#include "base_color.hpp"
#include "classic_shaders.hpp"

namespace rasterpipe {

VaryingMask FlatShader::varyingsRead() const { return materialVaryingsRead(material_) | kEyePositionVaryings; }

void FlatShader::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    // glTF 2.0 §3.9.5: a back face (of a double-sided material) is lit with the flipped normal.
    const Vec3f n = batch.frontFacing ? batch.faceNormal : -batch.faceNormal;
    const float shininess = classicShininess(material_);
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f base) {
        const FragmentInput input = batch.laneInput(lane);
        const ClassicLightSums sums = classicLightSums(lighting_, n, input.varyings.eyePosition(), shininess);
        return Vec4f{classicRadiance(material_, base.xyz(), sums) + materialEmission(material_, input),
                     alphaModeOutput(material_, base.w)};
    });
}

}  // namespace rasterpipe
