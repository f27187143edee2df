// Decoding a PNG held in memory (a glTF texture) through libpng, into the channel values
// OpenImageIO would hand over for it (image/decoded_image.hpp): every PNG colour type and
// bit depth, palette and tRNS transparency expanded to RGB(A), interlaced or not, as
// OpenImageIO's PNG reader does with png_set_expand. tests/image/test_png_reader.cpp checks
// the two give bit-identical floats. Without it every scene with a PNG texture would load
// OpenImageIO's ~250 libraries (oiio/oiio_module.hpp).
//
// Not here: other formats (oiio/oiio_image_decoder.hpp), gamma or colour-profile chunks
// (ignored, as OpenImageIO ignores them when reading pixels), sRGB decoding (src/gltf).
#pragma once

#include <cstddef>

#include <rasterpipe/image/decoded_image.hpp>

namespace rasterpipe {

// True when `bytes` start with the PNG signature (PNG 1.2 §3.1).
bool isPngSignature(const unsigned char* bytes, std::size_t size);

// Throws std::runtime_error saying why the bytes cannot be decoded (corrupt or truncated
// data, absurd size: checkDecodableImage).
DecodedImage decodePngBytes(const unsigned char* bytes, std::size_t size);

}  // namespace rasterpipe
