// Materials: the subset of glTF 2.0 materials (§3.9) that rasterpipe renders, and the flat
// colours of the JSON scene format.
//
// Implements: base colour factor × base colour texture × COLOR_0, alpha modes OPAQUE, MASK
// (alphaCutoff) and BLEND, doubleSided, emissive factor and texture, KHR_materials_unlit.
// Lit materials are shaded with Lambert's diffuse term (lights in scene.hpp).
// Does not implement: metallic-roughness PBR, normal and occlusion maps (they are read and
// ignored by the glTF loader, with a note in docs/scene-format.md).
#pragma once

#include <string>

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/scene/texture.hpp>

namespace rasterpipe {

enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
    std::string name;
    Vec4f baseColorFactor{1, 1, 1, 1};  // linear light, straight alpha
    TextureBinding baseColorTexture;
    Vec3f emissiveFactor{0, 0, 0};
    TextureBinding emissiveTexture;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    bool unlit = false;  // KHR_materials_unlit, or "shading": "unlit" in a JSON scene
};

}  // namespace rasterpipe
