// Materials: the glTF 2.0 metallic-roughness material (§3.9) that rasterpipe renders, and the
// colours and shading choices of the JSON scene format.
//
// Implements: base colour factor × base colour texture × COLOR_0; metallic and roughness
// factors × the metallicRoughness texture (B metalness, G roughness, §3.9.2); the normal
// texture with its scale, the occlusion texture with its strength, emissive factor × texture
// (KHR_materials_emissive_strength folded into the factor); alpha modes OPAQUE, MASK
// (alphaCutoff) and BLEND; doubleSided; KHR_materials_unlit; and which shader draws it
// (ShadingModel). Every texture has its own texCoord set and KHR_texture_transform.
// Does not implement: any other material extension (clearcoat, transmission, sheen, …).
#pragma once

#include <string>

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/scene/texture.hpp>

namespace rasterpipe {

enum class AlphaMode { Opaque, Mask, Blend };

// Which shader draws a material:
// - MetallicRoughness: glTF 2.0 Appendix B, the default for glTF materials
//   (shaders-cpu/pbr_shader.hpp, docs/shading.md);
// - Lambert: the older diffuse-only shader, colour = base × Σ E·max(0, N·L) + emission (no
//   1/π), the default of JSON primitives ("shading": "lambert");
// - Unlit: the base colour exactly (KHR_materials_unlit, "shading": "unlit");
// - Flat, Gouraud, BlinnPhong: the classic models of shaders-cpu/classic_shaders.hpp (one
//   Blinn-Phong lighting per face, per vertex interpolated, per pixel), chosen only by
//   --shader (docs/shading.md).
enum class ShadingModel { MetallicRoughness, Lambert, Unlit, Flat, Gouraud, BlinnPhong };

struct Material {
    std::string name;
    Vec4f baseColorFactor{1, 1, 1, 1};  // linear light, straight alpha
    TextureBinding baseColorTexture;
    // §3.9.2: metalness and roughness, each factor × its channel of the texture (linear).
    float metallicFactor = 1;
    float roughnessFactor = 1;
    TextureBinding metallicRoughnessTexture;  // B: metalness, G: roughness (linear data)
    TextureBinding normalTexture;             // §3.9.3: tangent space, linear data
    float normalScale = 1;
    TextureBinding occlusionTexture;          // R channel, linear data
    float occlusionStrength = 1;
    Vec3f emissiveFactor{0, 0, 0};            // × KHR_materials_emissive_strength
    TextureBinding emissiveTexture;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    ShadingModel shading = ShadingModel::MetallicRoughness;

    bool unlit() const { return shading == ShadingModel::Unlit; }
};

// "pbr", "lambert", "unlit", "flat", "gouraud", "blinn-phong": the model's name in JSON scenes, traces and messages.
constexpr const char* shadingModelName(ShadingModel model) {
    switch (model) {
        case ShadingModel::MetallicRoughness: return "pbr";
        case ShadingModel::Lambert: return "lambert";
        case ShadingModel::Unlit: return "unlit";
        case ShadingModel::Flat: return "flat";
        case ShadingModel::Gouraud: return "gouraud";
        case ShadingModel::BlinnPhong: return "blinn-phong";
    }
    return "?";
}

}  // namespace rasterpipe
