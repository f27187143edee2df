// The Blinn-Phong light sums and their combination, shared by the flat, Gouraud and
// Blinn-Phong shaders (classic_shaders.hpp).
#include <algorithm>
#include <cmath>

#include "classic_shaders.hpp"
#include "metallic_roughness_brdf.hpp"

namespace rasterpipe {

namespace {

constexpr float kMinShininess = 1, kMaxShininess = 2048;
constexpr float kDielectricSpecular = 0.04f;  // F0 at ior 1.5, as the metallic-roughness model

}  // namespace

float classicShininess(const Material& material) {
    const float roughness = std::clamp(material.roughnessFactor, 0.0f, 1.0f);
    const float alpha = std::max(roughness * roughness, 1e-3f);
    return std::clamp(2 / (alpha * alpha) - 2, kMinShininess, kMaxShininess);
}

Vec3f viewDirectionAt(Vec3f position, bool orthographic) {
    Vec3f v = orthographic ? Vec3f{0, 0, 1} : -position;
    return lengthSquared(v) > 0 ? normalize(v) : Vec3f{0, 0, 1};
}

ClassicLightSums classicLightSums(const ClassicLighting& lighting, Vec3f n, Vec3f position, float shininess) {
    ClassicLightSums sums;
    const Vec3f v = viewDirectionAt(position, lighting.orthographic);
    for (const EyeSpaceLight& light : *lighting.lights) {
        if (light.kind == EyeSpaceLight::Kind::Ambient) {
            sums.diffuse += light.intensity;
            continue;
        }
        const LightIncidence incidence = lightIncidenceAt(light, position);
        const float nDotL = dot(n, incidence.towardsLight);
        if (nDotL <= 0) continue;
        sums.diffuse += incidence.illuminance * nDotL;
        const Vec3f h = incidence.towardsLight + v;
        if (lengthSquared(h) == 0) continue;
        const float nDotH = std::max(0.0f, dot(n, normalize(h)));
        sums.specular += incidence.illuminance * std::pow(nDotH, shininess);
    }
    return sums;
}

Vec3f classicRadiance(const Material& material, Vec3f base, const ClassicLightSums& sums) {
    const float metallic = std::clamp(material.metallicFactor, 0.0f, 1.0f);
    const Vec3f specularColor = Vec3f{1, 1, 1} * (kDielectricSpecular * (1 - metallic)) + base * metallic;
    return componentProduct(base, sums.diffuse) * (1 - metallic) + componentProduct(specularColor, sums.specular);
}

}  // namespace rasterpipe
