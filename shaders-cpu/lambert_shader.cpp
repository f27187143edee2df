#include "lambert_shader.hpp"

#include <algorithm>

#include "base_color.hpp"

namespace rasterpipe {

VaryingMask LambertShader::varyingsRead() const {
    return materialVaryingsRead(material_) | kNormalVaryings | kEyePositionVaryings;
}

void LambertShader::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f base) { return shadeLane(batch.laneInput(lane), base); });
}

Vec4f LambertShader::shadeLane(const FragmentInput& input, Vec4f base) const {
    Vec3f n = input.varyings.normal();
    n = lengthSquared(n) > 1e-12f ? normalize(n) : input.faceNormal;
    if (!input.frontFacing) n = -n;
    Vec3f irradiance{0, 0, 0};
    for (const EyeSpaceLight& light : lights_) {
        switch (light.kind) {
            case EyeSpaceLight::Kind::Ambient: irradiance += light.intensity; break;
            default: {
                LightIncidence incidence = lightIncidenceAt(light, input.varyings.eyePosition());
                irradiance += incidence.illuminance * std::max(0.0f, dot(n, incidence.towardsLight));
                break;
            }
        }
    }
    Vec3f emission = materialEmission(material_, input);
    return {base.x * irradiance.x + emission.x, base.y * irradiance.y + emission.y, base.z * irradiance.z + emission.z,
            alphaModeOutput(material_, base.w)};
}

}  // namespace rasterpipe
