// How a rendered image is stored in its file: the sample type (--bit-depth), the transfer
// function (sRGB-encoded for PNG and the other display formats, linear for OpenEXR, by the
// extension) and whether it has an alpha channel (docs/shading.md, "Outputs").
//
// Implements: the choice from the file name and the requested bit depth, with the errors
// for depths a format cannot hold. Does not implement: the writing (png_output.hpp).
#pragma once

#include <filesystem>
#include <string>

namespace rasterpipe {

enum class SampleFormat {
    Unorm8,   // 8-bit, sRGB-encoded: PNG's and every display format's default
    Unorm16,  // 16-bit, sRGB-encoded: --bit-depth 16 (PNG, TIFF)
    Half,     // 16-bit float, linear: OpenEXR's default
    Float,    // 32-bit float, linear: OpenEXR with --bit-depth 32
};

struct ImageEncoding {
    SampleFormat format = SampleFormat::Unorm8;
    bool alpha = false;

    bool linear() const { return format == SampleFormat::Half || format == SampleFormat::Float; }
};

// True for a file name ending in .exr (any case): OpenEXR, linear.
bool isOpenExrPath(const std::filesystem::path& path);

// The encoding of `path` at `bitDepth` (0: the format's default; 8, 16 or 32). OpenEXR takes
// 16 (half, the default) or 32 (float); other formats 8 (the default) or 16. Throws
// InputError naming `option` (e.g. "--bit-depth") for a depth the format cannot hold.
ImageEncoding imageEncodingFor(const std::filesystem::path& path, int bitDepth, bool alpha,
                               const std::string& option = "--bit-depth");

}  // namespace rasterpipe
