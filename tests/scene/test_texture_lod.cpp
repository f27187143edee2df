// The level of detail λ and the mip level it picks, by each TextureLodRule
// (include/rasterpipe/scene/texture.hpp): the GL formula (OpenGL 4.6 §8.14.1, §8.14.3) and
// Mesa llvmpipe's approximation of it, at powers of two, between them, and at the exact ties.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <rasterpipe/scene/texture.hpp>

using namespace rasterpipe;

namespace {

// A 64×64 texture whose level k is the solid colour (k, 0, 0, 1): a sample's red channel
// tells which levels it read and, for *_MIPMAP_LINEAR, with what weights.
TextureBinding levelIndexTexture(TextureFilter minFilter) {
    auto texture = std::make_shared<Texture>();
    for (int size = 64, level = 0; size >= 1; size /= 2, ++level) {
        TextureLevel l;
        l.width = l.height = size;
        l.texels.assign(static_cast<std::size_t>(size) * size, Vec4f{static_cast<float>(level), 0, 0, 1});
        texture->levels.push_back(std::move(l));
    }
    TextureBinding binding;
    binding.texture = texture;
    binding.sampler.minFilter = minFilter;
    binding.sampler.magFilter = TextureFilter::Linear;
    return binding;
}

// The red channel of a sample whose footprint is `rho` texels per pixel step along u.
float sampledLevel(const TextureBinding& binding, double rho, TextureLodRule rule) {
    float step = static_cast<float>(rho / 64.0);
    return sampleTexture(binding, {0.3f, 0.6f}, {step, 0}, {0, step}, rule).x;
}

// log2 ρ² by Mesa's lp_build_fast_log2, written out independently: x = m · 2^e, m in [1, 2).
double referenceFastLog2(double x) {
    int e = 0;
    double m = std::frexp(x, &e);  // m in [0.5, 1)
    return (e - 1) + (2 * m - 1);
}

}  // namespace

TEST(TextureLod, ExactRulesAreLog2OfRho) {
    for (double rho : {1.0, 1.5, 2.0, 3.0, 7.25, 100.0}) {
        EXPECT_DOUBLE_EQ(textureLevelOfDetail(rho * rho, TextureLodRule::PerPixel), std::log2(rho)) << rho;
        EXPECT_DOUBLE_EQ(textureLevelOfDetail(rho * rho, TextureLodRule::PerQuad), std::log2(rho)) << rho;
    }
}

TEST(TextureLod, NoFootprintIsMagnification) {
    for (TextureLodRule rule : {TextureLodRule::PerPixel, TextureLodRule::PerQuad, TextureLodRule::Llvmpipe}) {
        EXPECT_LT(textureLevelOfDetail(0.0, rule), 0.0);
        EXPECT_LT(textureLevelOfDetail(std::nan(""), rule), 0.0);
    }
}

TEST(TextureLod, LlvmpipeIsExactAtPowersOfTwo) {
    for (int k = -6; k <= 12; ++k) {
        double rhoSquared = std::ldexp(1.0, k);
        EXPECT_EQ(textureLevelOfDetail(rhoSquared, TextureLodRule::Llvmpipe), 0.5 * k) << "rho² = 2^" << k;
    }
}

TEST(TextureLod, LlvmpipeIsPiecewiseLinearAndNeverAbove) {
    double worst = 0;
    for (double rhoSquared = 1.0; rhoSquared < 64.0; rhoSquared *= 1.0137) {
        double approximate = textureLevelOfDetail(rhoSquared, TextureLodRule::Llvmpipe);
        EXPECT_NEAR(approximate, 0.5 * referenceFastLog2(rhoSquared), 1e-6) << rhoSquared;
        double below = 0.5 * std::log2(rhoSquared) - approximate;
        EXPECT_GE(below, -1e-6) << rhoSquared;
        worst = std::max(worst, below);
    }
    // The largest gap of log2 x and x − 1 on [1, 2) is at x = 1/ln 2: 0.0861; λ is half of it.
    double m = 1 / std::log(2.0);
    EXPECT_NEAR(worst, 0.5 * (std::log2(m) - (m - 1)), 2e-4);
    EXPECT_GT(worst, 0.04);  // so the two rules really differ
}

TEST(TextureLod, LinearMipmapLinearBlendsTheLevelsAroundLambda) {
    TextureBinding binding = levelIndexTexture(TextureFilter::LinearMipmapLinear);
    // λ = log2 2.8 = 1.485: levels 1 and 2, weight 0.485 on level 2.
    EXPECT_NEAR(sampledLevel(binding, 2.8, TextureLodRule::PerPixel), std::log2(2.8), 1e-5);
    // llvmpipe: ½ fast_log2(7.84) = ½ (2 + 7.84/4 − 1) = 1.48.
    EXPECT_NEAR(sampledLevel(binding, 2.8, TextureLodRule::Llvmpipe), 0.5 * (2 + 7.84 / 4 - 1), 1e-5);
    // Beyond the last level (6, 1×1): that level alone.
    EXPECT_FLOAT_EQ(sampledLevel(binding, 1000.0, TextureLodRule::PerPixel), 6.0f);
    // Magnified: level 0.
    EXPECT_FLOAT_EQ(sampledLevel(binding, 0.5, TextureLodRule::Llvmpipe), 0.0f);
}

TEST(TextureLod, NearestMipLevelTiesGoToTheFinerLevelInGlAndTheCoarserInLlvmpipe) {
    TextureBinding binding = levelIndexTexture(TextureFilter::NearestMipmapNearest);
    // A footprint of (2, 2) texels per pixel step in x: ρ² = 8 exactly, ρ = 2^1.5, the tie
    // λ = 1.5 between levels 1 and 2.
    Vec2f diagonal{2.0f / 64, 2.0f / 64}, none{0, 0};
    EXPECT_FLOAT_EQ(sampleTexture(binding, {0.3f, 0.6f}, diagonal, none, TextureLodRule::PerPixel).x, 1.0f);  // ⌈λ + ½⌉ − 1
    EXPECT_FLOAT_EQ(sampleTexture(binding, {0.3f, 0.6f}, diagonal, none, TextureLodRule::Llvmpipe).x, 2.0f);  // ⌊λ + ½⌋
    double tie = std::sqrt(8.0);
    // Either side of the tie both agree.
    for (TextureLodRule rule : {TextureLodRule::PerPixel, TextureLodRule::Llvmpipe}) {
        EXPECT_FLOAT_EQ(sampledLevel(binding, tie * 0.999, rule), 1.0f);
        EXPECT_FLOAT_EQ(sampledLevel(binding, tie * 1.001, rule), 2.0f);
        EXPECT_FLOAT_EQ(sampledLevel(binding, 5.0, rule), 2.0f);   // λ = 2.32
        EXPECT_FLOAT_EQ(sampledLevel(binding, 6.0, rule), 3.0f);   // λ = 2.58
    }
}

TEST(TextureLod, MinificationStartsAboveOneTexelPerPixel) {
    // NEAREST minification and LINEAR magnification on a 2×1 texture (black | white), sampled
    // a quarter texel from the boundary: LINEAR gives grey, NEAREST black.
    auto texture = std::make_shared<Texture>();
    texture->levels.push_back(TextureLevel{2, 1, {Vec4f{0, 0, 0, 1}, Vec4f{1, 1, 1, 1}}});
    TextureBinding binding;
    binding.texture = texture;
    binding.sampler.magFilter = TextureFilter::Linear;
    binding.sampler.minFilter = TextureFilter::Nearest;
    binding.sampler.wrapS = binding.sampler.wrapT = TextureWrap::ClampToEdge;
    Vec2f uv{0.375f, 0.5f};  // texel coordinate 0.75: 0.25 into the white texel's filter
    for (TextureLodRule rule : {TextureLodRule::PerPixel, TextureLodRule::Llvmpipe}) {
        float one = 0.5f;  // one texel per pixel step: λ = 0, magnification (c = 0)
        EXPECT_FLOAT_EQ(sampleTexture(binding, uv, {one, 0}, {0, one}, rule).x, 0.25f);
        float more = 0.5f * 1.01f;
        EXPECT_FLOAT_EQ(sampleTexture(binding, uv, {more, 0}, {0, more}, rule).x, 0.0f);
    }
}
