// glTF 2.0 materials (§3.9), textures and samplers (§3.8) → rasterpipe::Material.
//
// Implements: baseColorFactor, baseColorTexture, emissiveFactor, emissiveTexture
// (+ KHR_materials_emissive_strength), alphaMode / alphaCutoff, doubleSided,
// KHR_materials_unlit, KHR_texture_transform (offset, rotation, scale, texCoord), sampler
// wrap modes and filters (an absent filter takes LINEAR / LINEAR_MIPMAP_LINEAR), the default
// material (§3.9.6) for primitives without one.
// Read and ignored (docs/scene-format.md): metallicFactor, roughnessFactor and their texture,
// normalTexture, occlusionTexture, and any other material extension.
#pragma once

#include <string>
#include <vector>

#include <rasterpipe/scene/material.hpp>

namespace tinygltf {
class Model;
}

namespace rasterpipe::gltf {

class ImageDecoder;

// materials[index] (or the default material for −1). Warnings (a texture that cannot be
// used) are appended to `warnings`; structural errors throw InputError.
Material readMaterial(const tinygltf::Model& model, int index, const ImageDecoder& images, const std::string& file,
                      std::vector<std::string>& warnings);

}  // namespace rasterpipe::gltf
