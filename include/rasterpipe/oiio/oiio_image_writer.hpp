// Writing 8-bit sRGB pixels through OpenImageIO, in any format it knows by the file's
// extension, atomically (io/atomic_output.hpp): no partial file, an existing file untouched.
//
// This is the general path; the `rasterpipe` executable reaches it through the OpenImageIO
// module (oiio/oiio_module.hpp) for every format but PNG, which image/png_writer.hpp writes
// with libpng (tests/image/test_png_writer.cpp shows both write the same pixels).
#pragma once

#include <filesystem>
#include <vector>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/image/image_encoding.hpp>

namespace rasterpipe {

// Tags the image sRGB and "Software: rasterpipe". Throws InputError naming the file when
// OpenImageIO does not know the format or cannot write it, or the write fails (a full disk):
// formats OpenImageIO can encode into memory are, and the bytes written with checked writes;
// the others are read back after writing.
void writeSrgb8ImageWithOiio(const std::filesystem::path& path, const Srgb8Image& image);

// A display-linear image (straight alpha) in `encoding`: 16-bit samples sRGB-encoded with
// the exact curve, clamped to [0, 1], tagged sRGB (PNG, TIFF); or OpenEXR half or float,
// linear, not clamped, alpha premultiplied as OpenEXR's convention has it (Kainz et al.,
// "Technical Introduction to OpenEXR", §"Premultiplied alpha"). Same checks as above.
void writeImageWithOiio(const std::filesystem::path& path, const LinearImage& image, const ImageEncoding& encoding);

// Frames of one size as the subimages of one file (OpenImageIO's "multiimage" formats: GIF)
// at `framesPerSecond` (stored as a rational, GIF rounds the delay to 1/100 s), looping
// forever. Throws InputError naming the file for a format without several images, frames of
// different sizes, or a failed write.
void writeSrgb8AnimationWithOiio(const std::filesystem::path& path, const std::vector<Srgb8Image>& frames,
                                 double framesPerSecond);

}  // namespace rasterpipe
