// Writing 8-bit sRGB pixels as a PNG file through libpng, atomically (io/atomic_output.hpp):
// no partial file, an existing file untouched.
//
// The common output of rasterpipe (`render`, `stages`) is an 8-bit PNG. libpng writes it
// without OpenImageIO, whose dependency chain costs ~0.5 s to load (oiio/oiio_module.hpp).
// The file carries what OpenImageIO's PNG writer puts in one (oiio/oiio_image_writer.hpp):
// the same pixels, straight alpha, sRGB with gAMA and cHRM, "Software: rasterpipe", zlib
// level 6; tests/image/test_png_writer.cpp reads both back and compares them.
//
// Also: the same PNG into a stream (standard output), for `-o -`.
// Not here: other formats (image/png_output.hpp sends them to OpenImageIO), reading PNGs.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include <rasterpipe/image/framebuffer.hpp>

namespace rasterpipe {

// 1 to 4 channels: grey, grey + alpha, RGB, RGBA. Throws InputError naming the file when it
// cannot be written.
void writeSrgb8Png(const std::filesystem::path& path, const Srgb8Image& image);

// The same PNG into an open stream (standard output for `-o -`): not atomic, a stream cannot
// be; a failed write throws InputError naming `name` after what was written went out.
void writeSrgb8PngToStream(std::FILE* stream, const Srgb8Image& image, const std::string& name);

}  // namespace rasterpipe
