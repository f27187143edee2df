// Texture sampling at coordinates no texture has: NaN, ±Inf, and values far beyond int's
// range in texels, with derivatives just as bad. Found by fuzz/fuzz_geometry: ⌊u⌋ converted
// to int was undefined behaviour. OpenGL leaves the texel undefined; rasterpipe returns one
// of the texture's own texels (or a mix of them), never a non-finite colour.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include <rasterpipe/scene/texture.hpp>

using namespace rasterpipe;

namespace {

// 4×4 with two mip levels below; texel k of level l has red = 100·l + k, a different value
// for every texel, so a sample's red channel says which texels it read.
std::shared_ptr<Texture> numberedTexture() {
    auto texture = std::make_shared<Texture>();
    for (int size = 4, level = 0; size >= 1; size /= 2, ++level) {
        TextureLevel l;
        l.width = l.height = size;
        for (int k = 0; k < size * size; ++k) l.texels.push_back(Vec4f{100.0f * level + k, 0.5f, 0.25f, 1});
        texture->levels.push_back(std::move(l));
    }
    return texture;
}

}  // namespace

TEST(TextureSampling, ExtremeCoordinatesGiveFiniteColoursFromTheTexture) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float coordinates[] = {nan, inf, -inf, 1e30f, -1e30f, 3e9f, -3e9f, std::numeric_limits<float>::max()};
    const Vec2f derivatives[] = {{0, 0}, {nan, 0}, {inf, inf}, {1e30f, 0}, {0.01f, 0.01f}};
    TextureBinding binding;
    binding.texture = numberedTexture();
    int samples = 0;
    for (TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Linear, TextureFilter::NearestMipmapNearest,
                                 TextureFilter::LinearMipmapNearest, TextureFilter::NearestMipmapLinear,
                                 TextureFilter::LinearMipmapLinear}) {
        for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::MirroredRepeat}) {
            binding.sampler = {wrap, wrap, filter == TextureFilter::Nearest ? filter : TextureFilter::Linear, filter};
            for (float u : coordinates) {
                for (Vec2f d : derivatives) {
                    for (TextureLodRule rule : {TextureLodRule::PerPixel, TextureLodRule::PerQuad, TextureLodRule::Llvmpipe}) {
                        Vec4f c = sampleTexture(binding, {u, 0.3f}, d, d, rule);
                        ++samples;
                        ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w))
                            << "u " << u << " filter " << static_cast<int>(filter);
                        // A mix of texels: red within the texture's range, the constant channels exact.
                        EXPECT_GE(c.x, 0.0f);
                        EXPECT_LE(c.x, 200.0f);
                        EXPECT_FLOAT_EQ(c.y, 0.5f);
                        EXPECT_FLOAT_EQ(c.w, 1.0f);
                    }
                }
            }
        }
    }
    EXPECT_EQ(samples, 6 * 3 * 8 * 5 * 3);
}

TEST(TextureSampling, NearestAtANaNCoordinateReadsTexelZeroOfTheRow) {
    TextureBinding binding;
    binding.texture = numberedTexture();
    binding.sampler.magFilter = TextureFilter::Nearest;
    // v = 0.3 is row 1 of 4; NaN u reads column 0: texel 4.
    Vec4f c = sampleTexture(binding, {std::numeric_limits<float>::quiet_NaN(), 0.3f}, {0, 0}, {0, 0});
    EXPECT_EQ(c.x, 4.0f);
}
