// The classic shading models (--shader flat|gouraud|blinn-phong): Blinn-Phong lighting
// (Blinn 1977) evaluated once per face normal, once per vertex and interpolated (Gouraud
// 1971), or once per pixel. Lit by the same lights as the Lambert shader (the scene's, or
// the camera-fixed default rig; docs/shading.md).
//
// Implements, for the light sums at a point with unit normal n, view direction v:
//   D = Σ_ambient E + Σ_lights E · max(0, N·L)
//   S = Σ_lights E · max(0, N·H)^s        (only where N·L > 0; H = normalize(L + V))
//   colour = base · (1 − metallic) · D + mix(0.04, base, metallic) · S + emission
// where base is the material's base colour (factor × texture × COLOR_0), metallic its factor
// and s the shininess 2/α² − 2 of α = roughness² (the usual Blinn-Phong ↔ Beckmann match,
// Walter et al. 2007), clamped to [1, 2048]. Like the Lambert shader, E is used as the
// illuminance without 1/π. Flat: n is the face normal (flipped on back faces), the sums are
// taken at each fragment's position (so a point light still varies across a face). Gouraud:
// D and S computed at the three vertices of the drawn triangle (with their own normals),
// interpolated perspective-correct to each fragment and combined there with the fragment's
// base colour (OpenGL's separate specular colour, the texture modulating the diffuse part).
// Blinn-Phong: the sums per pixel with the shading normal of surface_normal.hpp (normal map
// included).
// Does not implement: textures for metallic and roughness (the factors only), image-based
// light (use pbr), shadows.
#pragma once

#include <vector>

#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/scene/material.hpp>

#include "punctual_light.hpp"

namespace rasterpipe {

// The light sums of the classic model at one point.
struct ClassicLightSums {
    Vec3f diffuse{0, 0, 0};   // D
    Vec3f specular{0, 0, 0};  // S
};

// What the classic shaders share: the lights (eye space) and the camera's kind.
struct ClassicLighting {
    const std::vector<EyeSpaceLight>* lights = nullptr;
    bool orthographic = false;  // V = +Z instead of −P
};

// s = 2/α² − 2 with α = roughness², clamped to [1, 2048].
float classicShininess(const Material& material);

// The unit direction towards the eye from eye-space point `position`.
Vec3f viewDirectionAt(Vec3f position, bool orthographic);

ClassicLightSums classicLightSums(const ClassicLighting& lighting, Vec3f n, Vec3f position, float shininess);

// base · (1 − metallic) · D + mix(0.04, base, metallic) · S (no emission).
Vec3f classicRadiance(const Material& material, Vec3f base, const ClassicLightSums& sums);

// What the three share: the material, the lights, the alpha mask's discard.
class ClassicShader : public FragmentShader {
public:
    ClassicShader(const Material& material, ClassicLighting lighting) : material_(material), lighting_(lighting) {}
    bool mayDiscard() const override { return material_.alphaMode == AlphaMode::Mask; }

protected:
    const Material& material_;
    ClassicLighting lighting_;
};

class FlatShader final : public ClassicShader {
public:
    using ClassicShader::ClassicShader;
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

class GouraudShader final : public ClassicShader {
public:
    using ClassicShader::ClassicShader;
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

class BlinnPhongShader final : public ClassicShader {
public:
    using ClassicShader::ClassicShader;
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

}  // namespace rasterpipe
