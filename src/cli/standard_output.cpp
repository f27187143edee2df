#include "standard_output.hpp"

#include <unistd.h>

#include <cstdio>

#include <rasterpipe/image/png_writer.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::cli {

void requirePipedStandardOutput(const std::string& option) {
    if (isatty(STDOUT_FILENO) == 1) {
        throw InputError("", option, "standard output is a terminal: redirect it (> out.png) or pipe it");
    }
}

void writeSrgb8PngToStandardOutput(const Srgb8Image& image) {
    writeSrgb8PngToStream(stdout, image, "standard output");
}

}  // namespace rasterpipe::cli
