#include "pbr_shader.hpp"

#include <algorithm>
#include <cmath>

#include "base_color.hpp"
#include "metallic_roughness_brdf.hpp"
#include "surface_normal.hpp"

namespace rasterpipe {

namespace {

// factor × the channel of a linear texture, or the factor alone.
Vec4f sampleBinding(const TextureBinding& binding, const FragmentInput& input) {
    Vec2f uv, dx, dy;
    bindingTexcoords(binding, input, uv, dx, dy);
    return sampleTexture(binding, uv, dx, dy, input.textureLod);
}

}  // namespace

MetallicRoughnessShader::MetallicRoughnessShader(const Material& material, const ShadingContext& context)
    : material_(material), context_(context) {
    for (const EyeSpaceLight& light : context.lights)
        if (light.kind == EyeSpaceLight::Kind::Ambient) ambientRadiance_ += light.intensity;
}

VaryingMask MetallicRoughnessShader::varyingsRead() const {
    VaryingMask mask = materialVaryingsRead(material_) | surfaceNormalVaryingsRead(material_) | kEyePositionVaryings;
    if (material_.metallicRoughnessTexture || material_.occlusionTexture) mask |= kTexcoordVaryings;
    return mask;
}

void MetallicRoughnessShader::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    Vec3f normals[kMaxBatchLanes];
    shadingNormals(material_, batch, normals);
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f base) {
        Vec3f c = shadeLane(batch.laneInput(lane), base.xyz(), normals[lane]);
        return Vec4f{c, alphaModeOutput(material_, base.w)};
    });
}

Vec3f MetallicRoughnessShader::shadeLane(const FragmentInput& input, Vec3f baseColor, Vec3f n) const {
    // §3.9.2: metalness from B, roughness from G of the metallic-roughness texture.
    float metallic = material_.metallicFactor, roughness = material_.roughnessFactor;
    if (material_.metallicRoughnessTexture) {
        Vec4f t = sampleBinding(material_.metallicRoughnessTexture, input);
        metallic *= t.z;
        roughness *= t.y;
    }
    metallic = std::clamp(metallic, 0.0f, 1.0f);
    roughness = std::clamp(roughness, 0.0f, 1.0f);
    const MetallicRoughnessSample sample{baseColor, metallic, alphaFromRoughness(roughness)};
    const Vec3f position = input.varyings.eyePosition();
    Vec3f v = context_.orthographic ? Vec3f{0, 0, 1} : -position;
    v = lengthSquared(v) > 0 ? normalize(v) : Vec3f{0, 0, 1};

    Vec3f color{0, 0, 0};
    for (const EyeSpaceLight& light : context_.lights) {
        if (light.kind == EyeSpaceLight::Kind::Ambient) continue;
        LightIncidence incidence = lightIncidenceAt(light, position);
        float nDotL = dot(n, incidence.towardsLight);
        if (nDotL <= 0) continue;
        color += componentProduct(metallicRoughnessBrdf(sample, n, v, incidence.towardsLight), incidence.illuminance) * nDotL;
    }

    if (context_.environment || ambientRadiance_.x > 0 || ambientRadiance_.y > 0 || ambientRadiance_.z > 0) {
        float nDotV = std::abs(dot(n, v));
        Vec2f ab = splitSumBrdf(nDotV, roughness);
        Vec3f r = n * (2 * dot(n, v)) - v;
        Vec3f irradiance = ambientRadiance_ * kPi, prefiltered = ambientRadiance_;
        if (context_.environment) {
            irradiance += context_.environment->irradiance(normalize(context_.eyeToWorld * n));
            prefiltered += context_.environment->prefilteredRadiance(normalize(context_.eyeToWorld * r), roughness);
        }
        Vec3f diffuse = componentProduct(baseColor, irradiance) * (1 / kPi);
        float dielectricAlbedo = kDielectricF0 * ab.x + ab.y;
        Vec3f dielectric = diffuse * (1 - dielectricAlbedo) + prefiltered * dielectricAlbedo;
        Vec3f metal = componentProduct(prefiltered, baseColor * ab.x + Vec3f{1, 1, 1} * ab.y);
        Vec3f indirect = dielectric * (1 - metallic) + metal * metallic;
        if (material_.occlusionTexture) {
            float ao = sampleBinding(material_.occlusionTexture, input).x;
            indirect *= 1 + material_.occlusionStrength * (ao - 1);
        }
        color += indirect;
    }
    return color + materialEmission(material_, input);
}

}  // namespace rasterpipe
