// The render target: colour (linear light, straight-alpha RGBA, float) and depth (float,
// cleared to 1 = the far plane) for every sample of every pixel.
//
// Implements: per-sample storage for supersampling anti-aliasing (samples 1, 2, 4, 8, 16),
// the box-filter resolve in linear light, the conversion to 8-bit sRGB.
// Does not implement: compression of any kind, a stencil buffer.
#pragma once

#include <cstdint>
#include <vector>

#include <rasterpipe/image/huge_page_allocator.hpp>
#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

// A resolved image: one linear-light RGBA value per pixel, row 0 at the top.
struct LinearImage {
    int width = 0;
    int height = 0;
    std::vector<Vec4f, HugePageAllocator<Vec4f>> pixels;  // huge pages, as the framebuffer's

    const Vec4f& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// 8-bit sRGB-encoded pixels, interleaved, `channels` (3 or 4) per pixel.
struct Srgb8Image {
    int width = 0;
    int height = 0;
    int channels = 3;
    std::vector<std::uint8_t> bytes;
};

class Framebuffer {
public:
    Framebuffer(int width, int height, int samplesPerPixel);
    // Cleared to `linearColor` and `depth` as it is made (one pass over the memory, not two).
    Framebuffer(int width, int height, int samplesPerPixel, Vec4f linearColor, float depth = 1.0f);

    int width() const { return width_; }
    int height() const { return height_; }
    int samplesPerPixel() const { return samples_; }

    void clear(Vec4f linearColor, float depth = 1.0f);

    Vec4f& color(int x, int y, int sample) { return color_[index(x, y, sample)]; }
    const Vec4f& color(int x, int y, int sample) const { return color_[index(x, y, sample)]; }
    float& depth(int x, int y, int sample) { return depth_[index(x, y, sample)]; }
    float depth(int x, int y, int sample) const { return depth_[index(x, y, sample)]; }
    // All samples of pixel (x, y), contiguous.
    Vec4f* colorSamples(int x, int y) { return &color_[index(x, y, 0)]; }
    float* depthSamples(int x, int y) { return &depth_[index(x, y, 0)]; }
    const float* depthSamples(int x, int y) const { return &depth_[index(x, y, 0)]; }

    // True when both hold the same size and every colour and depth sample has the same bits.
    bool identicalTo(const Framebuffer& other) const;

    // The mean of each pixel's samples, in linear light (a box filter over the pixel).
    LinearImage resolve() const;

private:
    std::size_t index(int x, int y, int sample) const {
        return (static_cast<std::size_t>(y) * width_ + x) * samples_ + sample;
    }
    int width_, height_, samples_;
    // Huge pages: first touching these is most of a small render's cost (huge_page_allocator.hpp).
    std::vector<Vec4f, HugePageAllocator<Vec4f>> color_;
    std::vector<float, HugePageAllocator<float>> depth_;
};

// Linear → 8-bit sRGB with the exact transfer function. RGB only when `withAlpha` is false.
Srgb8Image encodeToSrgb8(const LinearImage& image, bool withAlpha);

}  // namespace rasterpipe
