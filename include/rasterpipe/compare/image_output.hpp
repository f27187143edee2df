// Writing the pictures `rasterpipe compare` produces: 8-bit PNG files written atomically
// (writeFileAtomically: never a partial file), and the same PNG bytes in memory for the HTML
// report's data: URIs.
//
// Not here: making the pictures (difference_picture.hpp, side_by_side.hpp).
#pragma once

#include <filesystem>
#include <string>

#include <OpenImageIO/imagebuf.h>

namespace rasterpipe::compare {

// Throws InputError(path, "", why) when the file cannot be written.
void writePngAtomically(const std::filesystem::path& path, const OIIO::ImageBuf& image);

// The bytes of `image` as an 8-bit PNG (values clamped to 0..1).
std::string encodePng(const OIIO::ImageBuf& image);

}  // namespace rasterpipe::compare
