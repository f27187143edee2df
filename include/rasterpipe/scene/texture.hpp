// Textures and their samplers, as glTF 2.0 defines them (§3.8 Textures, §5.26 sampler).
//
// Implements: a decoded texture with its mip chain in linear-light RGBA float, the sampler
// state (wrap modes, filters), KHR_texture_transform, and sampling with a screen-space
// footprint for mip selection.
// Does not implement: anisotropic filtering, compressed texture formats.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear,
};

struct TextureSampler {
    TextureWrap wrapS = TextureWrap::Repeat;
    TextureWrap wrapT = TextureWrap::Repeat;
    TextureFilter magFilter = TextureFilter::Linear;
    TextureFilter minFilter = TextureFilter::LinearMipmapLinear;
};

struct TextureLevel {
    int width = 0, height = 0;
    std::vector<Vec4f> texels;  // linear light (colour textures are sRGB-decoded on load)
};

struct Texture {
    std::string name;
    std::vector<TextureLevel> levels;  // level 0 is the full image; mips follow
};

// KHR_texture_transform: uv' = T(offset) · R(rotation) · S(scale) · uv.
struct TextureTransform {
    Vec2f offset{0, 0};
    float rotation = 0;  // radians
    Vec2f scale{1, 1};
    bool present = false;
};

struct TextureBinding {
    std::shared_ptr<const Texture> texture;  // null: no texture
    TextureSampler sampler;
    int texcoordSet = 0;  // TEXCOORD_n (0 or 1)
    TextureTransform transform;

    explicit operator bool() const { return texture != nullptr; }
};

// Applies the binding's texture transform to uv (and to its derivatives, without offset).
Vec2f applyTextureTransform(const TextureTransform& transform, Vec2f uv, bool withOffset = true);

// Samples `binding` at uv with screen-space derivatives duvdx, duvdy (for mip selection).
Vec4f sampleTexture(const TextureBinding& binding, Vec2f uv, Vec2f duvdx, Vec2f duvdy);

}  // namespace rasterpipe
