// An image decoded from a file's bytes, before it becomes a texture: channel values in 0..1
// exactly as stored, as OpenImageIO hands them over when asked for floats (an 8-bit v is
// v × (1/255), a 16-bit v is v × (1/65535), each factor a float), no sRGB decoding, straight
// alpha. Both texture decoders produce it: libpng for PNG (image/png_reader.hpp) and
// OpenImageIO for every other format (oiio/oiio_image_decoder.hpp).
//
// Not here: turning it into a texture level (sRGB decoding, grey to RGB: src/gltf).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <rasterpipe/raster/fixed_point.hpp>

namespace rasterpipe {

struct DecodedImage {
    int width = 0, height = 0;
    int channels = 0;           // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
    std::vector<float> values;  // row by row from the top, channels interleaved
};

// Texels are stored as four floats: 2^25 of them (a 5792² image) take 512 MiB plus mips.
inline constexpr std::size_t kMaxDecodedTexels = std::size_t{1} << 25;

// Checked from the file's header, before any pixel is decoded. Throws std::runtime_error.
inline void checkDecodableImage(int width, int height, int channels) {
    if (width < 1 || height < 1 || width > kMaxImageDimension || height > kMaxImageDimension || channels < 1 ||
        channels > 4) {
        throw std::runtime_error("unsupported image size or channel count (" + std::to_string(width) + "x" +
                                 std::to_string(height) + ", " + std::to_string(channels) + " channels)");
    }
    if (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > kMaxDecodedTexels) {
        throw std::runtime_error("the image is absurdly large (" + std::to_string(width) + "x" + std::to_string(height) +
                                 " texels, more than " + std::to_string(kMaxDecodedTexels) + ")");
    }
}

}  // namespace rasterpipe
