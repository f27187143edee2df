// Texture sampling as the OpenGL 4.6 specification defines it (§8.14 "Texture
// Minification", §8.14.2 "Coordinate Wrapping and Texel Selection"), which is what glTF 2.0
// samplers refer to.
#include <rasterpipe/scene/texture.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace rasterpipe {

namespace {

int wrapTexel(int i, int size, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge: return std::clamp(i, 0, size - 1);
        case TextureWrap::MirroredRepeat: {
            int period = 2 * size;
            int m = ((i % period) + period) % period;
            return m < size ? m : period - 1 - m;
        }
        case TextureWrap::Repeat:
        default:
            // For a power-of-two size, the mask is the same non-negative remainder without a
            // division (two's complement); most textures are powers of two.
            if ((size & (size - 1)) == 0) return i & (size - 1);
            return ((i % size) + size) % size;
    }
}

// The wrapped texel coordinate after `wrapped` (which is wrapTexel(i)): wrapTexel(i + 1),
// without a second division for Repeat.
int nextWrappedTexel(int i, int wrapped, int size, TextureWrap wrap) {
    if (wrap == TextureWrap::Repeat) return wrapped + 1 == size ? 0 : wrapped + 1;
    return wrapTexel(i + 1, size, wrap);
}

// ⌊c⌋ as an int for any double c. Texel coordinates beyond ±2^30 (no texture is that large,
// and Repeat has lost every bit of the fraction long before) are clamped there, and NaN (an
// interpolated coordinate that overflowed) reads as 0: converting a double outside int's
// range is undefined behaviour (C++20 [conv.fpint]), and OpenGL leaves the texel undefined.
constexpr double kMaxTexelIndex = 1 << 30;
int floorToTexelIndex(double c) {
    if (std::isnan(c)) return 0;
    return static_cast<int>(std::floor(std::clamp(c, -kMaxTexelIndex, kMaxTexelIndex)));
}

// The bilinear weight uc − ⌊uc⌋: in [0, 1) already, unless floorToTexelIndex clamped or
// zeroed the index; then it is kept in [0, 1] (0 for NaN) so that the sample stays a mix of
// texels. Written as comparisons, which compile inline, rather than std::fmin/std::fmax (a
// library call each here): the same value for every input, NaN included, up to the sign of
// a zero weight, which cannot change a sum of non-negative texels times weights.
float filterWeight(double fraction) {
    const float f = static_cast<float>(fraction);
    return f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;
}

const Vec4f& texelAt(const TextureLevel& level, int x, int y) {
    return level.texels[static_cast<std::size_t>(y) * level.width + x];
}

// glTF UV (0, 0) is the top-left of the image (§3.8.1), i.e. texel row 0: no flip.
Vec4f sampleLevel(const TextureLevel& level, Vec2f uv, bool linear, const TextureSampler& sampler) {
    double u = static_cast<double>(uv.x) * level.width;
    double v = static_cast<double>(uv.y) * level.height;
    if (!linear) {
        return texelAt(level, wrapTexel(floorToTexelIndex(u), level.width, sampler.wrapS),
                       wrapTexel(floorToTexelIndex(v), level.height, sampler.wrapT));
    }
    double uc = u - 0.5, vc = v - 0.5;
    int i0 = floorToTexelIndex(uc), j0 = floorToTexelIndex(vc);
    float a = filterWeight(uc - i0), b = filterWeight(vc - j0);
    const int x0 = wrapTexel(i0, level.width, sampler.wrapS), x1 = nextWrappedTexel(i0, x0, level.width, sampler.wrapS);
    const int y0 = wrapTexel(j0, level.height, sampler.wrapT), y1 = nextWrappedTexel(j0, y0, level.height, sampler.wrapT);
    const Vec4f& t00 = texelAt(level, x0, y0);
    const Vec4f& t10 = texelAt(level, x1, y0);
    const Vec4f& t01 = texelAt(level, x0, y1);
    const Vec4f& t11 = texelAt(level, x1, y1);
    return (t00 * (1 - a) + t10 * a) * (1 - b) + (t01 * (1 - a) + t11 * a) * b;
}

// Mesa gallivm's lp_build_fast_log2: the unbiased exponent plus the mantissa in [1, 2),
// minus one, in float: exact at powers of two, otherwise below log2 x by up to 0.0861.
float fastLog2(float x) {
    std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    float exponent = static_cast<float>(static_cast<int>((bits >> 23) & 0xffu) - 128);
    float mantissa = std::bit_cast<float>((bits & 0x7fffffu) | 0x3f800000u);
    return exponent + mantissa;
}

// The mip level of *_MIPMAP_NEAREST: §8.14.3 takes ⌈λ + ½⌉ − 1 (ties to the finer level);
// llvmpipe takes ⌊λ + ½⌋ = ⌊(e + 1) / 2⌋ from the unbiased exponent e of ρ² (lp_build_ilog2_sqrt).
int nearestMipLevel(double lambda, double rhoSquared, TextureLodRule rule) {
    if (rule != TextureLodRule::Llvmpipe) return static_cast<int>(std::ceil(lambda + 0.5)) - 1;
    std::uint32_t bits = std::bit_cast<std::uint32_t>(static_cast<float>(rhoSquared));
    return (static_cast<int>((bits >> 23) & 0xffu) - 126) >> 1;
}

// Scale factor ρ (OpenGL §8.14.1, eq. 8.8): the larger footprint of one pixel step, in texels
// of `base`; kept squared (ρ² = max(|∂uv/∂x|², |∂uv/∂y|²)) so that no square root is taken.
double footprintRhoSquared(const TextureLevel& base, Vec2f duvdx, Vec2f duvdy) {
    double ax = static_cast<double>(duvdx.x) * base.width, ay = static_cast<double>(duvdx.y) * base.height;
    double bx = static_cast<double>(duvdy.x) * base.width, by = static_cast<double>(duvdy.y) * base.height;
    return std::max(ax * ax + ay * ay, bx * bx + by * by);
}

}  // namespace

const char* textureLodRuleName(TextureLodRule rule) {
    switch (rule) {
        case TextureLodRule::PerQuad: return "quad";
        case TextureLodRule::Llvmpipe: return "llvmpipe";
        case TextureLodRule::PerPixel:
        default: return "pixel";
    }
}

double textureLevelOfDetail(double rhoSquared, TextureLodRule rule) {
    if (!(rhoSquared > 0)) return -1.0;  // no footprint (or NaN): magnification
    if (rule == TextureLodRule::Llvmpipe) return 0.5f * fastLog2(static_cast<float>(rhoSquared));
    return 0.5 * std::log2(rhoSquared);  // λ = log2 ρ (eq. 8.6)
}

double textureLevelOfDetailAt(const TextureBinding& binding, Vec2f duvdx, Vec2f duvdy, TextureLodRule rule) {
    if (!binding.texture || binding.texture->levels.empty()) return -1.0;
    return textureLevelOfDetail(footprintRhoSquared(binding.texture->levels[0], duvdx, duvdy), rule);
}

Vec2f applyTextureTransform(const TextureTransform& transform, Vec2f uv, bool withOffset) {
    if (!transform.present) return uv;
    float c = std::cos(transform.rotation), s = std::sin(transform.rotation);
    Vec2f scaled{uv.x * transform.scale.x, uv.y * transform.scale.y};
    // KHR_texture_transform's rotation matrix: [cos sin; −sin cos] applied to (u, v).
    Vec2f rotated{c * scaled.x + s * scaled.y, -s * scaled.x + c * scaled.y};
    return withOffset ? rotated + transform.offset : rotated;
}

Vec4f sampleTexture(const TextureBinding& binding, Vec2f uv, Vec2f duvdx, Vec2f duvdy, TextureLodRule rule) {
    if (!binding.texture || binding.texture->levels.empty()) return {1, 1, 1, 1};
    const Texture& texture = *binding.texture;
    const TextureSampler& sampler = binding.sampler;
    const TextureLevel& base = texture.levels[0];
    const double rhoSquared = footprintRhoSquared(base, duvdx, duvdy);
    double lambda = textureLevelOfDetail(rhoSquared, rule);
    if (lambda <= 0) {
        return sampleLevel(base, uv, sampler.magFilter != TextureFilter::Nearest, sampler);
    }
    TextureFilter f = sampler.minFilter;
    bool linearWithin = f == TextureFilter::Linear || f == TextureFilter::LinearMipmapNearest ||
                        f == TextureFilter::LinearMipmapLinear;
    int maxLevel = static_cast<int>(texture.levels.size()) - 1;
    // Beyond the last level every rule picks the last level; clamping here keeps an infinite
    // λ (an overflowed footprint) out of the integer conversions below.
    lambda = std::min(lambda, static_cast<double>(maxLevel) + 1);
    switch (f) {
        case TextureFilter::Nearest:
        case TextureFilter::Linear: return sampleLevel(base, uv, linearWithin, sampler);
        case TextureFilter::NearestMipmapNearest:
        case TextureFilter::LinearMipmapNearest: {
            int level = std::clamp(nearestMipLevel(lambda, rhoSquared, rule), 0, maxLevel);
            return sampleLevel(texture.levels[level], uv, linearWithin, sampler);
        }
        default: {
            double clamped = std::min(lambda, static_cast<double>(maxLevel));
            int lo = static_cast<int>(std::floor(clamped));
            int hi = std::min(lo + 1, maxLevel);
            float frac = static_cast<float>(clamped - lo);
            Vec4f a = sampleLevel(texture.levels[lo], uv, linearWithin, sampler);
            Vec4f b = sampleLevel(texture.levels[hi], uv, linearWithin, sampler);
            return a * (1 - frac) + b * frac;
        }
    }
}

}  // namespace rasterpipe
