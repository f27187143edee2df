// `-o -`: the PNG written to standard output instead of a file, for pipes
// (`rasterpipe render model.glb -o - | convert - …`). A stream cannot be written atomically:
// the bytes go out as libpng makes them, and a failed write exits 2 after part went out.
// A terminal is refused (before anything is rendered): PNG bytes would garble it.
//
// Implements: the check and the write. Does not implement: the commands' text output, which
// moves to standard error while the picture holds standard output (each command decides).
#pragma once

#include <string>

#include <rasterpipe/image/framebuffer.hpp>

namespace rasterpipe::cli {

// The word that means standard output.
inline constexpr const char* kStandardOutputName = "-";

// Throws InputError naming `option` when standard output is a terminal.
void requirePipedStandardOutput(const std::string& option);

void writeSrgb8PngToStandardOutput(const Srgb8Image& image);

}  // namespace rasterpipe::cli
