// Textures and their samplers, as glTF 2.0 defines them (§3.8 Textures, §5.26 sampler).
//
// Implements: a decoded texture with its mip chain in linear-light RGBA float, the sampler
// state (wrap modes, filters), KHR_texture_transform, and sampling with a screen-space
// footprint for mip selection, by one of three level-of-detail rules (TextureLodRule).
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

// How the level of detail λ is found (OpenGL 4.6 §8.14.1 leaves the derivatives and the
// scale factor ρ to the implementation, within bounds):
// - PerPixel: derivatives by forward differences from each pixel centre to the next, and
//   λ = log2 ρ exactly, ρ the larger of the two footprint lengths (eq. 8.6–8.8): the
//   specification's formula, pixel by pixel, for teaching and stepping through.
// - PerQuad: what GPUs do. One ρ for each 2×2 quad of pixels, quads aligned to OpenGL's
//   window origin (the bottom-left corner), from coarse differences of the quad's lower-left
//   pixel to its right and upper neighbours (GLSL dFdxCoarse/dFdyCoarse; helper pixels
//   outside the triangle are extrapolated), and λ = log2 ρ exactly.
// - Llvmpipe: PerQuad, with λ as Mesa's llvmpipe computes it (gallivm lp_build_lod_selector,
//   default settings): ½ · fast_log2(ρ²), where fast_log2(x) = exponent + mantissa − 1 is
//   piecewise linear (exact at powers of two, up to 0.086 low in between); *_MIPMAP_NEAREST
//   takes level ⌊log2 ρ + ½⌋ from the exponent bits of ρ² (ties to the coarser level, where
//   §8.14.3 takes the finer), and minification starts at ρ² > 1. The default, so that a
//   `--samples 1` render matches the reference GL implementation pixel for pixel
//   (tests/gltf/gl_reference); every rule is within what OpenGL allows.
enum class TextureLodRule { PerPixel, PerQuad, Llvmpipe };
inline constexpr TextureLodRule kDefaultTextureLodRule = TextureLodRule::Llvmpipe;

// "pixel", "quad", "llvmpipe": the rule's name on the command line and in traces.
const char* textureLodRuleName(TextureLodRule rule);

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

// Samples `binding` at uv with screen-space derivatives duvdx, duvdy (for mip selection),
// choosing the level of detail by `rule` (the derivatives come from the same rule).
Vec4f sampleTexture(const TextureBinding& binding, Vec2f uv, Vec2f duvdx, Vec2f duvdy,
                    TextureLodRule rule = kDefaultTextureLodRule);

// λ by `rule` from the squared footprint lengths in texels, ρ² (exposed for the tests).
double textureLevelOfDetail(double rhoSquared, TextureLodRule rule);

// λ that sampleTexture computes for `binding` with these derivatives (−1: magnified, or no
// texture), before any clamping to the texture's levels (the mip-level view shows it).
double textureLevelOfDetailAt(const TextureBinding& binding, Vec2f duvdx, Vec2f duvdy,
                              TextureLodRule rule = kDefaultTextureLodRule);

}  // namespace rasterpipe
