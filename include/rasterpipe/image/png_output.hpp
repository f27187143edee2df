// Writing images through OpenImageIO, atomically (io/atomic_output.hpp): a failed write
// leaves no partial file and an existing file untouched.
#pragma once

#include <filesystem>

#include <rasterpipe/image/framebuffer.hpp>

namespace rasterpipe {

// Writes 8-bit sRGB pixels; the format follows the extension (PNG for .png). Throws
// InputError naming the file when OpenImageIO cannot write it.
void writeSrgb8Image(const std::filesystem::path& path, const Srgb8Image& image);

}  // namespace rasterpipe
