#include <rasterpipe/image/png_reader.hpp>

#include <csetjmp>
#include <stdexcept>
#include <cstring>
#include <string>
#include <vector>

#include <png.h>

#include "libpng_errors.hpp"

namespace rasterpipe {

namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

// OpenImageIO converts an n-bit value to float by multiplying with the float reciprocal of
// the largest value, not by dividing (the two differ in the last bit for 126 of the 256
// 8-bit values); we convert exactly as it does.
constexpr float kReciprocal8 = 1.0f / 255.0f;
constexpr float kReciprocal16 = 1.0f / 65535.0f;

struct MemorySource {
    const unsigned char* bytes = nullptr;
    std::size_t size = 0, offset = 0;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t length) {
    auto* source = static_cast<MemorySource*>(png_get_io_ptr(png));
    if (length > source->size - source->offset) png_error(png, "the PNG data ends early");
    std::memcpy(out, source->bytes + source->offset, length);
    source->offset += length;
}

// The read state, owned by decodePngBytes and destroyed by PngReadGuard. Trivially
// destructible, because libpng's longjmp leaves the frames that use it (libpng_errors.hpp).
struct PngReading {
    png_structp png = nullptr;
    png_infop info = nullptr;
    MemorySource source;
    PngFailure failure;
};

struct PngHeader {
    int width = 0, height = 0, channels = 0, bitDepth = 0;
    std::size_t rowBytes = 0;
};

// Reads the header and sets up the same transformation OpenImageIO's PNG reader asks for:
// png_set_expand (palette → RGB, tRNS → alpha, grey below 8 bits → 8 bits); 16-bit samples
// stay big-endian in the rows and are converted below.
bool readPngHeader(PngReading* reading, PngHeader* header) {
    if (setjmp(png_jmpbuf(reading->png))) return false;
    png_set_read_fn(reading->png, &reading->source, readFromMemory);
    png_read_info(reading->png, reading->info);
    png_set_expand(reading->png);
    png_set_interlace_handling(reading->png);
    png_read_update_info(reading->png, reading->info);
    header->width = static_cast<int>(png_get_image_width(reading->png, reading->info));
    header->height = static_cast<int>(png_get_image_height(reading->png, reading->info));
    header->channels = png_get_channels(reading->png, reading->info);
    header->bitDepth = png_get_bit_depth(reading->png, reading->info);
    header->rowBytes = png_get_rowbytes(reading->png, reading->info);
    return true;
}

bool readPngRows(PngReading* reading, png_bytep* rows) {
    if (setjmp(png_jmpbuf(reading->png))) return false;
    png_read_image(reading->png, rows);
    png_read_end(reading->png, nullptr);
    return true;
}

struct PngReadGuard {
    PngReading& reading;
    ~PngReadGuard() { png_destroy_read_struct(&reading.png, reading.info ? &reading.info : nullptr, nullptr); }
};

}  // namespace

bool isPngSignature(const unsigned char* bytes, std::size_t size) {
    return size >= sizeof kPngSignature && std::memcmp(bytes, kPngSignature, sizeof kPngSignature) == 0;
}

DecodedImage decodePngBytes(const unsigned char* bytes, std::size_t size) {
    if (!isPngSignature(bytes, size)) throw std::runtime_error("not a PNG image");
    PngReading reading;
    reading.source = {bytes, size, 0};
    reading.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reading.failure, onPngError, onPngWarning);
    if (!reading.png) throw std::runtime_error("cannot decode the image: libpng cannot start");
    PngReadGuard guard{reading};
    reading.info = png_create_info_struct(reading.png);
    if (!reading.info) throw std::runtime_error("cannot decode the image: libpng cannot start");

    PngHeader header;
    if (!readPngHeader(&reading, &header)) {
        throw std::runtime_error(std::string("cannot decode the image: ") + reading.failure.message);
    }
    checkDecodableImage(header.width, header.height, header.channels);
    std::vector<unsigned char> pixels(header.rowBytes * static_cast<std::size_t>(header.height));
    std::vector<png_bytep> rows(static_cast<std::size_t>(header.height));
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels.data() + y * header.rowBytes;
    if (!readPngRows(&reading, rows.data())) {
        throw std::runtime_error(std::string("cannot decode the image: ") + reading.failure.message);
    }

    DecodedImage image{header.width, header.height, header.channels, {}};
    const std::size_t count = static_cast<std::size_t>(header.width) * header.height * header.channels;
    image.values.resize(count);
    if (header.bitDepth == 16) {
        for (std::size_t i = 0; i < count; ++i) {
            const unsigned value = (static_cast<unsigned>(pixels[2 * i]) << 8) | pixels[2 * i + 1];  // big-endian
            image.values[i] = static_cast<float>(value) * kReciprocal16;
        }
    } else {
        for (std::size_t i = 0; i < count; ++i) image.values[i] = static_cast<float>(pixels[i]) * kReciprocal8;
    }
    return image;
}

}  // namespace rasterpipe
