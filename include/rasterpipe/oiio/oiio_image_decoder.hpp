// Decoding an image held in memory (a glTF image, glTF 2.0 §3.8.3) through OpenImageIO:
// PNG, JPEG, BMP, GIF or WebP, recognised by their signature bytes, into channel values as
// stored (image/decoded_image.hpp).
//
// Reached through the OpenImageIO module (oiio/oiio_module.hpp), loaded only when a scene
// has an image that is not a PNG (PNGs are decoded by libpng, image/png_reader.hpp, into
// identical values). Not here: sRGB decoding and mip levels (src/gltf/gltf_images.cpp).
#pragma once

#include <cstddef>
#include <filesystem>

#include <rasterpipe/image/decoded_image.hpp>

namespace rasterpipe {

// Throws std::runtime_error saying why the bytes cannot be decoded (unknown signature,
// corrupt data, absurd size or channel count).
DecodedImage decodeImageBytesWithOiio(const unsigned char* bytes, std::size_t size);

// A linear-light image file (an --environment: .hdr, .exr, or anything OpenImageIO reads)
// as RGB floats, the first three channels (a grey image repeated into all three). Throws
// InputError naming the file.
DecodedImage readLinearImageFileWithOiio(const std::filesystem::path& path);

}  // namespace rasterpipe
