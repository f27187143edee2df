#include "gltf_materials.hpp"

#include <cmath>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>

#include "gltf_images.hpp"

namespace rasterpipe::gltf {

namespace {

TextureWrap wrapFrom(int code, const std::string& file, const std::string& place) {
    switch (code) {
        case TINYGLTF_TEXTURE_WRAP_REPEAT: return TextureWrap::Repeat;
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrap::MirroredRepeat;
        default: throw InputError(file, place, "unknown wrap mode " + std::to_string(code));
    }
}

TextureFilter filterFrom(int code, TextureFilter absent, bool magnification, const std::string& file,
                         const std::string& place) {
    switch (code) {
        case -1: return absent;
        case TINYGLTF_TEXTURE_FILTER_NEAREST: return TextureFilter::Nearest;
        case TINYGLTF_TEXTURE_FILTER_LINEAR: return TextureFilter::Linear;
        default: break;
    }
    if (!magnification) {
        switch (code) {
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: return TextureFilter::NearestMipmapNearest;
            case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: return TextureFilter::LinearMipmapNearest;
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: return TextureFilter::NearestMipmapLinear;
            case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: return TextureFilter::LinearMipmapLinear;
            default: break;
        }
    }
    throw InputError(file, place, "unknown " + std::string(magnification ? "magFilter " : "minFilter ") + std::to_string(code));
}

double finiteNumber(const tinygltf::Value& v, const std::string& file, const std::string& place) {
    if (!v.IsNumber()) throw InputError(file, place, "expected a number");
    double d = v.GetNumberAsDouble();
    if (!std::isfinite(d)) throw InputError(file, place, "expected a finite number");
    return d;
}

Vec2f vec2From(const tinygltf::Value& v, const std::string& file, const std::string& place) {
    if (!v.IsArray() || v.ArrayLen() != 2) throw InputError(file, place, "expected an array of 2 numbers");
    return {static_cast<float>(finiteNumber(v.Get(0), file, place + "[0]")),
            static_cast<float>(finiteNumber(v.Get(1), file, place + "[1]"))};
}

// KHR_texture_transform on a textureInfo: offset, rotation (radians), scale, texCoord.
void readTextureTransform(const tinygltf::ExtensionMap& extensions, TextureBinding& binding, const std::string& file,
                          const std::string& place) {
    auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end()) return;
    const tinygltf::Value& t = it->second;
    const std::string p = place + ".extensions.KHR_texture_transform";
    if (!t.IsObject()) throw InputError(file, p, "expected an object");
    binding.transform.present = true;
    if (t.Has("offset")) binding.transform.offset = vec2From(t.Get("offset"), file, p + ".offset");
    if (t.Has("scale")) binding.transform.scale = vec2From(t.Get("scale"), file, p + ".scale");
    if (t.Has("rotation")) binding.transform.rotation = static_cast<float>(finiteNumber(t.Get("rotation"), file, p + ".rotation"));
    if (t.Has("texCoord")) {
        const tinygltf::Value& tc = t.Get("texCoord");
        if (!tc.IsInt()) throw InputError(file, p + ".texCoord", "expected an integer");
        binding.texcoordSet = tc.Get<int>();
    }
}

// A textureInfo (§5.22; also normalTextureInfo, occlusionTextureInfo, which add scale or
// strength): its texture, sampler, texCoord and KHR_texture_transform. `srgb`: colour data.
template <typename Info>
TextureBinding readTextureInfo(const tinygltf::Model& model, const Info& info, bool srgb, const ImageDecoder& images,
                               const std::string& file, const std::string& place, std::vector<std::string>& warnings) {
    TextureBinding binding;
    if (info.index < 0) return binding;
    if (static_cast<std::size_t>(info.index) >= model.textures.size()) {
        throw InputError(file, place + ".index", "texture " + std::to_string(info.index) + " does not exist");
    }
    const tinygltf::Texture& texture = model.textures[static_cast<std::size_t>(info.index)];
    const std::string texturePlace = "textures[" + std::to_string(info.index) + "]";
    binding.texcoordSet = info.texCoord;
    readTextureTransform(info.extensions, binding, file, place);
    if (binding.texcoordSet < 0 || binding.texcoordSet > 1) {
        warnings.push_back(file + ": " + place + ": TEXCOORD_" + std::to_string(binding.texcoordSet) +
                           " is not supported (only TEXCOORD_0 and TEXCOORD_1); the texture is ignored");
        return {};
    }
    if (texture.sampler >= 0) {
        if (static_cast<std::size_t>(texture.sampler) >= model.samplers.size()) {
            throw InputError(file, texturePlace + ".sampler", "sampler " + std::to_string(texture.sampler) + " does not exist");
        }
        const tinygltf::Sampler& s = model.samplers[static_cast<std::size_t>(texture.sampler)];
        const std::string samplerPlace = "samplers[" + std::to_string(texture.sampler) + "]";
        binding.sampler.wrapS = wrapFrom(s.wrapS, file, samplerPlace + ".wrapS");
        binding.sampler.wrapT = wrapFrom(s.wrapT, file, samplerPlace + ".wrapT");
        binding.sampler.magFilter = filterFrom(s.magFilter, TextureFilter::Linear, true, file, samplerPlace + ".magFilter");
        binding.sampler.minFilter =
            filterFrom(s.minFilter, TextureFilter::LinearMipmapLinear, false, file, samplerPlace + ".minFilter");
    }
    if (texture.source < 0) {
        warnings.push_back(file + ": " + texturePlace + ": no source image rasterpipe can decode (KHR_texture_basisu and "
                           "EXT_texture_webp sources are not supported); the texture is ignored");
        return {};
    }
    if (static_cast<std::size_t>(texture.source) >= model.images.size()) {
        throw InputError(file, texturePlace + ".source", "image " + std::to_string(texture.source) + " does not exist");
    }
    binding.texture = images.texture(texture.source, srgb);
    if (!binding.texture) {
        warnings.push_back(file + ": images[" + std::to_string(texture.source) + "]: " + images.failure(texture.source) +
                           "; " + place + " is ignored (rendered as if it were white)");
    }
    return binding;
}

}  // namespace

// Every glTF material without KHR_materials_unlit is the metallic-roughness material (§3.9.2).
constexpr ShadingModel kDefaultGltfShading = ShadingModel::MetallicRoughness;

Material readMaterial(const tinygltf::Model& model, int index, const ImageDecoder& images, const std::string& file,
                      std::vector<std::string>& warnings) {
    Material material;
    if (index < 0) {
        material.name = "default material (§3.9.6)";
        material.shading = kDefaultGltfShading;
        return material;
    }
    if (static_cast<std::size_t>(index) >= model.materials.size()) {
        throw InputError(file, "", "material " + std::to_string(index) + " does not exist");
    }
    const tinygltf::Material& m = model.materials[static_cast<std::size_t>(index)];
    const std::string place = "materials[" + std::to_string(index) + "]";
    material.name = m.name;
    const auto& factor = m.pbrMetallicRoughness.baseColorFactor;
    if (factor.size() != 4) throw InputError(file, place + ".pbrMetallicRoughness.baseColorFactor", "expected 4 numbers");
    for (int i = 0; i < 4; ++i) {
        if (!std::isfinite(factor[i]) || factor[i] < 0 || factor[i] > 1) {
            throw InputError(file, place + ".pbrMetallicRoughness.baseColorFactor", "values must be in [0, 1]");
        }
    }
    material.baseColorFactor = {static_cast<float>(factor[0]), static_cast<float>(factor[1]),
                                static_cast<float>(factor[2]), static_cast<float>(factor[3])};
    material.baseColorTexture = readTextureInfo(model, m.pbrMetallicRoughness.baseColorTexture, true, images, file,
                                                place + ".pbrMetallicRoughness.baseColorTexture", warnings);
    // §3.9.2: metallicFactor, roughnessFactor in [0, 1]; the texture's B and G channels, linear.
    auto unitFactor = [&](double value, const std::string& key) {
        if (!std::isfinite(value) || value < 0 || value > 1) throw InputError(file, place + key, "must be in [0, 1]");
        return static_cast<float>(value);
    };
    material.metallicFactor = unitFactor(m.pbrMetallicRoughness.metallicFactor, ".pbrMetallicRoughness.metallicFactor");
    material.roughnessFactor = unitFactor(m.pbrMetallicRoughness.roughnessFactor, ".pbrMetallicRoughness.roughnessFactor");
    material.metallicRoughnessTexture =
        readTextureInfo(model, m.pbrMetallicRoughness.metallicRoughnessTexture, false, images, file,
                        place + ".pbrMetallicRoughness.metallicRoughnessTexture", warnings);
    // §3.9.3: the normal texture (scale: any finite number) and the occlusion texture
    // (strength in [0, 1]), both linear data.
    material.normalTexture = readTextureInfo(model, m.normalTexture, false, images, file, place + ".normalTexture", warnings);
    if (!std::isfinite(m.normalTexture.scale)) throw InputError(file, place + ".normalTexture.scale", "must be a finite number");
    material.normalScale = static_cast<float>(m.normalTexture.scale);
    material.occlusionTexture =
        readTextureInfo(model, m.occlusionTexture, false, images, file, place + ".occlusionTexture", warnings);
    material.occlusionStrength = unitFactor(m.occlusionTexture.strength, ".occlusionTexture.strength");
    if (!m.emissiveFactor.empty()) {
        if (m.emissiveFactor.size() != 3) throw InputError(file, place + ".emissiveFactor", "expected 3 numbers");
        for (double e : m.emissiveFactor)
            if (!std::isfinite(e) || e < 0) throw InputError(file, place + ".emissiveFactor", "values must be ≥ 0");
        material.emissiveFactor = {static_cast<float>(m.emissiveFactor[0]), static_cast<float>(m.emissiveFactor[1]),
                                   static_cast<float>(m.emissiveFactor[2])};
    }
    auto strength = m.extensions.find("KHR_materials_emissive_strength");
    if (strength != m.extensions.end() && strength->second.Has("emissiveStrength")) {
        double s = finiteNumber(strength->second.Get("emissiveStrength"), file,
                                place + ".extensions.KHR_materials_emissive_strength.emissiveStrength");
        material.emissiveFactor = material.emissiveFactor * static_cast<float>(s);
    }
    material.emissiveTexture =
        readTextureInfo(model, m.emissiveTexture, true, images, file, place + ".emissiveTexture", warnings);
    if (m.alphaMode == "OPAQUE") material.alphaMode = AlphaMode::Opaque;
    else if (m.alphaMode == "MASK") material.alphaMode = AlphaMode::Mask;
    else if (m.alphaMode == "BLEND") material.alphaMode = AlphaMode::Blend;
    else throw InputError(file, place + ".alphaMode", "expected OPAQUE, MASK or BLEND, got \"" + m.alphaMode + "\"");
    if (!std::isfinite(m.alphaCutoff) || m.alphaCutoff < 0) {
        throw InputError(file, place + ".alphaCutoff", "must be a number ≥ 0");
    }
    material.alphaCutoff = static_cast<float>(m.alphaCutoff);
    material.doubleSided = m.doubleSided;
    material.shading =
        m.extensions.count("KHR_materials_unlit") > 0 ? ShadingModel::Unlit : kDefaultGltfShading;
    return material;
}

}  // namespace rasterpipe::gltf
