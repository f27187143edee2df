#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/image/srgb_tables.hpp>

#include <algorithm>
#include <cstring>

#include <rasterpipe/image/srgb.hpp>
#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

namespace {
// Image rows per task of the parallel resolve and encode.
constexpr std::size_t kRowsPerTask = 16;
}  // namespace

Framebuffer::Framebuffer(int width, int height, int samplesPerPixel)
    : width_(width),
      height_(height),
      samples_(samplesPerPixel),
      color_(static_cast<std::size_t>(width) * height * samplesPerPixel),
      depth_(static_cast<std::size_t>(width) * height * samplesPerPixel, 1.0f) {}

Framebuffer::Framebuffer(int width, int height, int samplesPerPixel, Vec4f linearColor, float depth)
    : width_(width),
      height_(height),
      samples_(samplesPerPixel),
      color_(static_cast<std::size_t>(width) * height * samplesPerPixel, linearColor),
      depth_(static_cast<std::size_t>(width) * height * samplesPerPixel, depth) {}

void Framebuffer::clear(Vec4f linearColor, float depth) {
    std::fill(color_.begin(), color_.end(), linearColor);
    std::fill(depth_.begin(), depth_.end(), depth);
}

bool Framebuffer::identicalTo(const Framebuffer& other) const {
    if (width_ != other.width_ || height_ != other.height_ || samples_ != other.samples_) return false;
    // Bits, not values: -0 and 0 differ, and a NaN equals itself.
    return std::memcmp(color_.data(), other.color_.data(), color_.size() * sizeof(Vec4f)) == 0 &&
           std::memcmp(depth_.data(), other.depth_.data(), depth_.size() * sizeof(float)) == 0;
}

LinearImage Framebuffer::resolve() const {
    LinearImage image{width_, height_, {}};
    image.pixels.resize(static_cast<std::size_t>(width_) * height_);
    parallelForRange(static_cast<std::size_t>(height_), kRowsPerTask, [&](std::size_t firstRow, std::size_t endRow) {
    for (int y = static_cast<int>(firstRow); y < static_cast<int>(endRow); ++y) {
        for (int x = 0; x < width_; ++x) {
            // Accumulate in double: 16 samples of float would round differently by sample order.
            double r = 0, g = 0, b = 0, a = 0;
            for (int s = 0; s < samples_; ++s) {
                const Vec4f& c = color(x, y, s);
                r += c.x;
                g += c.y;
                b += c.z;
                a += c.w;
            }
            double inv = 1.0 / samples_;
            image.pixels[static_cast<std::size_t>(y) * width_ + x] =
                Vec4f{static_cast<float>(r * inv), static_cast<float>(g * inv), static_cast<float>(b * inv),
                      static_cast<float>(a * inv)};
        }
    }
    });
    return image;
}

Srgb8Image encodeToSrgb8(const LinearImage& image, bool withAlpha) {
    Srgb8Image out{image.width, image.height, withAlpha ? 4 : 3, {}};
    const std::size_t channels = static_cast<std::size_t>(out.channels);
    out.bytes.resize(image.pixels.size() * channels);
    const std::size_t pixelsPerTask = kRowsPerTask * static_cast<std::size_t>(std::max(image.width, 1));
    parallelForRange(image.pixels.size(), pixelsPerTask, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Vec4f& p = image.pixels[i];
            std::uint8_t* bytes = &out.bytes[i * channels];
            bytes[0] = encodeSrgb8(p.x);  // = quantizeUnorm8(encodeSrgb(p.x)), by table
            bytes[1] = encodeSrgb8(p.y);
            bytes[2] = encodeSrgb8(p.z);
            if (withAlpha) bytes[3] = quantizeUnorm8(p.w);
        }
    });
    return out;
}

}  // namespace rasterpipe
