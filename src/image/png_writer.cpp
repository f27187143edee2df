#include <rasterpipe/image/png_writer.hpp>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <png.h>

#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>

#include "libpng_errors.hpp"

namespace rasterpipe {

namespace {

// OpenImageIO's default for PNG ("png:compressionLevel"), so that both writers make files
// of about the same size for the same time.
constexpr int kZlibCompressionLevel = 6;

int pngColorType(int channels) {
    switch (channels) {
        case 1: return PNG_COLOR_TYPE_GRAY;
        case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
        case 3: return PNG_COLOR_TYPE_RGB;
        default: return PNG_COLOR_TYPE_RGBA;
    }
}

// Encodes `rows` into `file`. Only trivially destructible objects live in this frame,
// which libpng's longjmp may leave (libpng_errors.hpp). Returns false with failure->message.
bool encodePng(std::FILE* file, const Srgb8Image& image, png_bytep* rows, PngFailure* failure) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, failure, onPngError, onPngWarning);
    if (!png) {
        std::snprintf(failure->message, sizeof failure->message, "libpng cannot start");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        std::snprintf(failure->message, sizeof failure->message, "libpng cannot start");
        return false;
    }
    // setjmp only as a whole controlling expression (C17 §7.13.1.1).
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, file);
    png_set_compression_level(png, kZlibCompressionLevel);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 pngColorType(image.channels), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // The sRGB chunk with the gAMA and cHRM chunks PNG 1.2 §4.2.2.5 recommends beside it for
    // older readers; rendering intent "absolute colorimetric", as OpenImageIO writes it.
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    png_text software{};
    software.compression = PNG_TEXT_COMPRESSION_NONE;
    software.key = const_cast<char*>("Software");
    software.text = const_cast<char*>("rasterpipe");
    png_set_text(png, info, &software, 1);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

// The rows libpng takes, after checking that the image can be a PNG at all.
std::vector<png_bytep> pngRows(const Srgb8Image& image, const std::string& name) {
    if (image.channels < 1 || image.channels > 4 || image.width < 1 || image.height < 1 ||
        image.bytes.size() != static_cast<std::size_t>(image.width) * image.height * image.channels) {
        throw InputError(name, "", "cannot write an image of " + std::to_string(image.width) + "x" +
                                       std::to_string(image.height) + " pixels and " + std::to_string(image.channels) +
                                       " channels as a PNG");
    }
    const std::size_t rowBytes = static_cast<std::size_t>(image.width) * image.channels;
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    // libpng takes non-const rows but only reads them when writing.
    auto* pixels = const_cast<std::uint8_t*>(image.bytes.data());
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels + y * rowBytes;
    return rows;
}

}  // namespace

void writeSrgb8PngToStream(std::FILE* stream, const Srgb8Image& image, const std::string& name) {
    std::vector<png_bytep> rows = pngRows(image, name);
    PngFailure failure;
    errno = 0;
    bool encoded = encodePng(stream, image, rows.data(), &failure);
    int writeError = errno;
    bool flushed = std::fflush(stream) == 0;
    if (!encoded) {
        std::string why = failure.message;
        if (writeError != 0) why += std::string(": ") + std::strerror(writeError);
        throw InputError(name, "", "cannot write the image: " + why);
    }
    if (!flushed) throw InputError(name, "", std::string("cannot write the image: ") + std::strerror(errno));
}

void writeSrgb8Png(const std::filesystem::path& path, const Srgb8Image& image) {
    std::vector<png_bytep> rows = pngRows(image, path.string());
    writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
        std::FILE* file = std::fopen(temporary.c_str(), "wb");
        if (!file) throw InputError(path.string(), "", std::string("cannot write the image: ") + std::strerror(errno));
        PngFailure failure;
        errno = 0;
        bool encoded = encodePng(file, image, rows.data(), &failure);
        // libpng's own fwrite reports only "Write Error"; errno, set by the failed write just
        // before libpng's error handler jumped back here, says why (a full disk, a size limit).
        int writeError = errno;
        // A full disk may also show up only at the flush in fclose.
        bool closed = std::fclose(file) == 0;
        if (!encoded) {
            std::string why = failure.message;
            if (writeError != 0) why += std::string(": ") + std::strerror(writeError);
            throw InputError(path.string(), "", "cannot write the image: " + why);
        }
        if (!closed) throw InputError(path.string(), "", std::string("cannot write the image: ") + std::strerror(errno));
    });
}

}  // namespace rasterpipe
