// Decoding a texture image held in memory (a glTF image, glTF 2.0 §3.8.3) through
// OpenImageIO: PNG, JPEG, BMP, GIF or WebP, recognised by their signature bytes, into one
// linear-light RGBA float level, sRGB-decoded with the exact transfer function when asked.
//
// Reached from the glTF loader through the OpenImageIO module (oiio/oiio_module.hpp), which
// is loaded only when a scene has images. Not here: mip levels (src/gltf/gltf_images.cpp),
// where the bytes come from.
#pragma once

#include <cstddef>

#include <rasterpipe/scene/texture.hpp>

namespace rasterpipe {

// Grey becomes RGB, a missing alpha 1. Throws std::runtime_error saying why the bytes
// cannot be decoded (unknown signature, corrupt data, absurd size or channel count).
TextureLevel decodeImageBytesWithOiio(const unsigned char* bytes, std::size_t size, bool srgb);

}  // namespace rasterpipe
