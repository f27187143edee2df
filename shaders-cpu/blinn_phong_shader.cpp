// Blinn-Phong per pixel, with the shading normal of surface_normal.hpp (classic_shaders.hpp).
#include "base_color.hpp"
#include "classic_shaders.hpp"
#include "surface_normal.hpp"

namespace rasterpipe {

VaryingMask BlinnPhongShader::varyingsRead() const {
    return materialVaryingsRead(material_) | surfaceNormalVaryingsRead(material_) | kEyePositionVaryings;
}

void BlinnPhongShader::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    Vec3f normals[kMaxBatchLanes];
    shadingNormals(material_, batch, normals);
    const float shininess = classicShininess(material_);
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f base) {
        const FragmentInput input = batch.laneInput(lane);
        const ClassicLightSums sums = classicLightSums(lighting_, normals[lane], input.varyings.eyePosition(), shininess);
        return Vec4f{classicRadiance(material_, base.xyz(), sums) + materialEmission(material_, input),
                     alphaModeOutput(material_, base.w)};
    });
}

}  // namespace rasterpipe
