// Writing rasterpipe's images, atomically (io/atomic_output.hpp): a failed write leaves no
// partial file and an existing file untouched. The format follows the extension: a PNG
// (.png, any case) is written by libpng (image/png_writer.hpp), every other format by
// OpenImageIO in the OpenImageIO module (oiio/oiio_module.hpp), loaded only then.
#pragma once

#include <filesystem>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/image/image_encoding.hpp>

namespace rasterpipe {

// Writes 8-bit sRGB pixels. Throws InputError naming the file when it cannot be written or
// the format is unknown, OiioModuleUnavailable when a non-PNG format needs the module and
// it cannot be loaded.
void writeSrgb8Image(const std::filesystem::path& path, const Srgb8Image& image);

// Writes a display-linear image (resolved and tone mapped) in `encoding`: 8-bit through
// encodeToSrgb8 and writeSrgb8Image (libpng for PNG, the fast path), 16-bit sRGB and linear
// OpenEXR through the OpenImageIO module. Throws as writeSrgb8Image.
void writeImage(const std::filesystem::path& path, const LinearImage& image, const ImageEncoding& encoding);

}  // namespace rasterpipe
