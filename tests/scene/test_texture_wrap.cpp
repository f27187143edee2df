// Coordinate wrapping (OpenGL 4.6 §8.14.2, Table 8.20) at every texel index from three
// periods below the texture to three above, for power-of-two and other sizes, each wrap mode,
// nearest and linear: the sampler must read the texels the specification's formulas name.
// The expected indices are computed here from the specification's own definitions (floor
// modulo for REPEAT, mirror() for MIRRORED_REPEAT, clamp for CLAMP_TO_EDGE), independently
// of the sampler's integer arithmetic (which masks for powers of two).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <rasterpipe/scene/texture.hpp>

using namespace rasterpipe;

namespace {

// Texel (x, y) holds (x, y, 0, 1): a sample's red and green say which texels it read.
std::shared_ptr<Texture> coordinateTexture(int width, int height) {
    auto texture = std::make_shared<Texture>();
    TextureLevel level;
    level.width = width;
    level.height = height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) level.texels.push_back(Vec4f{static_cast<float>(x), static_cast<float>(y), 0, 1});
    texture->levels.push_back(std::move(level));
    return texture;
}

// Table 8.20 with eq. 8.11: mirror(a) = a for a ≥ 0, −(1 + a) otherwise.
int wrappedBySpecification(int i, int size, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge: return i < 0 ? 0 : (i >= size ? size - 1 : i);
        case TextureWrap::MirroredRepeat: {
            const int a = static_cast<int>(i - 2.0 * size * std::floor(i / (2.0 * size))) - size;  // (i mod 2·size) − size
            const int mirrored = a >= 0 ? a : -(1 + a);
            return (size - 1) - mirrored;
        }
        case TextureWrap::Repeat:
        default: return static_cast<int>(i - size * std::floor(static_cast<double>(i) / size));
    }
}

TextureBinding bindingOf(std::shared_ptr<Texture> texture, TextureWrap wrap, TextureFilter filter) {
    TextureBinding binding;
    binding.texture = std::move(texture);
    binding.sampler.wrapS = binding.sampler.wrapT = wrap;
    binding.sampler.magFilter = filter;
    binding.sampler.minFilter = filter;
    return binding;
}

}  // namespace

TEST(TextureWrap, EveryModeReadsTheTexelsTheSpecificationNames) {
    const TextureWrap modes[] = {TextureWrap::Repeat, TextureWrap::MirroredRepeat, TextureWrap::ClampToEdge};
    const int sizes[] = {1, 2, 3, 4, 5, 7, 8, 16};
    int checked = 0;
    for (TextureWrap wrap : modes) {
        for (int width : sizes) {
            const int height = width == 1 ? 2 : 1 << (width % 4);  // a power of two: row centres exact in float
            const auto texture = coordinateTexture(width, height);
            const TextureBinding nearest = bindingOf(texture, wrap, TextureFilter::Nearest);
            const TextureBinding linear = bindingOf(texture, wrap, TextureFilter::Linear);
            for (int i = -3 * width; i <= 3 * width; ++i) {
                for (int j = -3 * height; j <= 3 * height; ++j) {
                    const Vec2f centre{(i + 0.5f) / width, (j + 0.5f) / height};
                    const Vec4f n = sampleTexture(nearest, centre, {0, 0}, {0, 0}, TextureLodRule::PerPixel);
                    ASSERT_EQ(n.x, static_cast<float>(wrappedBySpecification(i, width, wrap)))
                        << "nearest, size " << width << ", texel " << i;
                    ASSERT_EQ(n.y, static_cast<float>(wrappedBySpecification(j, height, wrap)))
                        << "nearest, height " << height << ", texel " << j;
                    // Halfway between the centres of texel i and i + 1 (weights ½, ½), on the
                    // centre row of texel j (weight 1 for row j).
                    const Vec2f between{static_cast<float>(i + 1) / width, (j + 0.5f) / height};
                    const Vec4f l = sampleTexture(linear, between, {0, 0}, {0, 0}, TextureLodRule::PerPixel);
                    const float expected = 0.5f * static_cast<float>(wrappedBySpecification(i, width, wrap)) +
                                           0.5f * static_cast<float>(wrappedBySpecification(i + 1, width, wrap));
                    // (i + 1) / width is exact in float only for a power-of-two width, so the
                    // weights are ½ up to a float's rounding of u; texels differ by whole units,
                    // so 1e-3 still tells every pair of texels apart.
                    ASSERT_NEAR(l.x, expected, 1e-3) << "linear, size " << width << ", between texels " << i << " and " << i + 1;
                    ASSERT_EQ(l.y, static_cast<float>(wrappedBySpecification(j, height, wrap))) << "linear row " << j;
                    ++checked;
                }
            }
        }
    }
    EXPECT_GT(checked, 1000);
}
