// libpng's error handling for png_reader.cpp and png_writer.cpp. libpng reports an error by
// calling a handler that must not return; ours keeps the message and longjmps back to the
// setjmp of the function that called libpng. Everything such a longjmp may skip — that
// function's frame, our I/O callbacks — holds only trivially destructible objects, and the
// message lives in plain storage, so the jump skips no destructor.
#pragma once

#include <cstdio>

#include <png.h>

namespace rasterpipe {

struct PngFailure {
    char message[256] = "";
};

[[noreturn]] inline void onPngError(png_structp png, png_const_charp message) {
    auto* failure = static_cast<PngFailure*>(png_get_error_ptr(png));
    std::snprintf(failure->message, sizeof failure->message, "%s", message);
    png_longjmp(png, 1);
}

// Warnings (an ancillary chunk with a bad CRC, an unknown sRGB profile) change nothing in
// the pixels we read or write.
inline void onPngWarning(png_structp, png_const_charp) {}

}  // namespace rasterpipe
