// The metallic-roughness shader: glTF 2.0's material model (§3.9.2, Appendix B), the default
// for glTF materials without KHR_materials_unlit. docs/shading.md describes it in full.
//
// Implements, per fragment in eye space:
//   colour = Σ_punctual f(l, v) · E · max(0, N·L)                   (f: metallic_roughness_brdf.hpp)
//          + occlusion · [image-based lighting + uniform ambient]
//          + emission
// with the inputs of §3.9: base colour factor × texture × COLOR_0; metalness and roughness
// factors × the metallic-roughness texture's B and G; the shading normal of
// surface_normal.hpp (normal texture, TANGENT or a per-pixel frame, back faces flipped);
// occlusion = 1 + strength · (texture R − 1), applied to indirect light only (§3.9.3: "the
// occlusion texture … indicates areas that receive less indirect lighting"); emission =
// factor × texture (KHR_materials_emissive_strength in the factor). Indirect light, split sum
// (environment_light.hpp), mirroring B.3.5's mixes:
//   dielectric = mix(c · E(n)/π, L_pre(r, roughness), 0.04 · A + B)
//   metal      = L_pre(r, roughness) · (c · A + B)
//   indirect   = mix(dielectric, metal, metallic)
// where E is the irradiance, L_pre the prefiltered radiance about r = reflect(−v, n) and
// (A, B) the split-sum table at (|N·V|, roughness). A JSON scene's ambient light is a uniform
// environment of that radiance through the same formulas. V is towards the eye: −P for a
// perspective camera, +Z for an orthographic one.
// Does not implement: any material extension but emissive_strength and unlit, shadows,
// multiple scattering.
#pragma once

#include <vector>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/scene/environment_light.hpp>
#include <rasterpipe/scene/material.hpp>

#include "punctual_light.hpp"

namespace rasterpipe {

// What the lit shaders of a frame share: the lights in eye space and the camera.
struct ShadingContext {
    std::vector<EyeSpaceLight> lights;          // punctual and ambient
    const EnvironmentLight* environment = nullptr;  // none when null
    Mat3f eyeToWorld = Mat3f::identity();       // rotates eye-space directions into the environment's
    bool orthographic = false;                  // V = +Z instead of −P
};

class MetallicRoughnessShader final : public FragmentShader {
public:
    MetallicRoughnessShader(const Material& material, const ShadingContext& context);
    VaryingMask varyingsRead() const override;
    bool mayDiscard() const override { return material_.alphaMode == AlphaMode::Mask; }
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;

private:
    Vec3f shadeLane(const FragmentInput& input, Vec3f baseColor, Vec3f n) const;

    const Material& material_;
    const ShadingContext& context_;
    Vec3f ambientRadiance_{0, 0, 0};  // Σ ambient lights
};

}  // namespace rasterpipe
