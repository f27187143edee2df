// The BRDF of the glTF 2.0 metallic-roughness material, exactly as the specification's
// Appendix B writes it ("BRDF Implementation", B.3 "Sample Implementation"): header-only, so
// that the shader and the tests evaluate the same few lines.
//
//   material   = mix(dielectric_brdf, metal_brdf, metallic)                       (B.2.3/B.3.5)
//   metal_brdf = specular_brdf(α) · (baseColor + (1 − baseColor) · (1 − |V·H|)⁵)  conductor Fresnel
//   dielectric = mix(diffuse_brdf(baseColor), specular_brdf(α), 0.04 + 0.96 · (1 − |V·H|)⁵)
//                                                                   fresnel_mix, ior 1.5 → f0 0.04
//   specular_brdf(α) = ν · D, α = roughness²                                      (B.3.2)
//   D = α² χ⁺(N·H) / (π ((N·H)² (α² − 1) + 1)²)                                   Trowbridge-Reitz/GGX
//   ν = χ⁺(H·L) χ⁺(H·V) / (2 (|N·V| √(α² + (1 − α²)(N·L)²) + |N·L| √(α² + (1 − α²)(N·V)²)))
//                                                                   height-correlated Smith
//   diffuse_brdf(c) = c / π                                                       (B.3.3)
//
// Implements: the BRDF value for one light direction (radiance = BRDF · E · max(0, N·L)).
// Does not implement: α = 0 (the note in B.3.2: it is clamped to kMinimumAlpha), multiple
// scattering, energy-conserving coupling (B.3.6 "Discussion": the spec's model is not).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

inline constexpr float kPi = std::numbers::pi_v<float>;
// B.3.2, note: "Implementations should never use α = 0 … α should be clamped to a small
// positive value". 1e-3 (roughness 0.032) keeps D's peak 1/(π α²) ≈ 3·10⁵ finite in float.
inline constexpr float kMinimumAlpha = 1e-3f;
inline constexpr float kDielectricF0 = 0.04f;  // ((1 − ior) / (1 + ior))², ior = 1.5

inline Vec3f componentProduct(Vec3f a, Vec3f b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

// α = roughness², clamped away from 0 (B.3.2 note).
inline float alphaFromRoughness(float roughness) { return std::max(roughness * roughness, kMinimumAlpha); }

// D, the Trowbridge-Reitz (GGX) distribution (B.3.2).
inline float ggxDistribution(float nDotH, float alpha) {
    if (nDotH <= 0) return 0;  // χ⁺(N·H)
    float a2 = alpha * alpha;
    float d = nDotH * nDotH * (a2 - 1) + 1;
    return a2 / (kPi * d * d);
}

// ν = G / (4 |N·L| |N·V|) with the height-correlated Smith G (B.3.2), without the χ⁺ factors.
inline float smithHeightCorrelatedVisibility(float absNDotL, float absNDotV, float alpha) {
    float a2 = alpha * alpha;
    float v = absNDotL * std::sqrt(a2 + (1 - a2) * absNDotV * absNDotV);
    float l = absNDotV * std::sqrt(a2 + (1 - a2) * absNDotL * absNDotL);
    float sum = v + l;
    return sum > 0 ? 0.5f / sum : 0.0f;
}

// (1 − |V·H|)⁵, the weight of Schlick's Fresnel (B.3.4).
inline float fresnelWeight(float absVDotH) {
    float m = std::clamp(1 - absVDotH, 0.0f, 1.0f);
    float m2 = m * m;
    return m2 * m2 * m;
}

struct MetallicRoughnessSample {
    Vec3f baseColor;  // linear
    float metallic = 0;
    float alpha = 1;  // roughness², clamped
};

// The BRDF value for unit vectors n (shading normal), v (towards the eye), l (towards the
// light), B.3.5's "full code" term by term. 0 when l is below the horizon of n is the
// caller's business: the cosine factor max(0, N·L) multiplies this.
inline Vec3f metallicRoughnessBrdf(const MetallicRoughnessSample& m, Vec3f n, Vec3f v, Vec3f l) {
    Vec3f sum = l + v;
    float sumLength = length(sum);
    Vec3f h = sumLength > 0 ? sum / sumLength : n;
    float nDotH = dot(n, h), vDotH = dot(v, h), lDotH = dot(l, h);
    float w = fresnelWeight(std::abs(vDotH));
    float specular = 0;
    if (lDotH > 0 && vDotH > 0) {  // χ⁺(H·L) χ⁺(H·V)
        specular = smithHeightCorrelatedVisibility(std::abs(dot(n, l)), std::abs(dot(n, v)), m.alpha) *
                   ggxDistribution(nDotH, m.alpha);
    }
    Vec3f diffuse = m.baseColor * (1 / kPi);
    float dielectricFresnel = kDielectricF0 + (1 - kDielectricF0) * w;
    Vec3f dielectric = diffuse * (1 - dielectricFresnel) + Vec3f{1, 1, 1} * (specular * dielectricFresnel);
    Vec3f metalFresnel = m.baseColor + (Vec3f{1, 1, 1} - m.baseColor) * w;
    Vec3f metal = metalFresnel * specular;
    return dielectric * (1 - m.metallic) + metal * m.metallic;
}

}  // namespace rasterpipe
