// Writing rasterpipe's images, atomically (io/atomic_output.hpp): a failed write leaves no
// partial file and an existing file untouched. The format follows the extension: a PNG
// (.png, any case) is written by libpng (image/png_writer.hpp), every other format by
// OpenImageIO in the OpenImageIO module (oiio/oiio_module.hpp), loaded only then.
#pragma once

#include <filesystem>

#include <rasterpipe/image/framebuffer.hpp>

namespace rasterpipe {

// Writes 8-bit sRGB pixels. Throws InputError naming the file when it cannot be written or
// the format is unknown, OiioModuleUnavailable when a non-PNG format needs the module and
// it cannot be loaded.
void writeSrgb8Image(const std::filesystem::path& path, const Srgb8Image& image);

}  // namespace rasterpipe
