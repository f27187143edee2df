// PNG textures decoded by libpng (image/png_reader.hpp) are bit-identical to the same bytes
// decoded by OpenImageIO (oiio/oiio_image_decoder.hpp), and both equal the values computed
// here from the samples the test wrote: every colour type and bit depth, palettes, tRNS
// transparency, Adam7 interlacing; then every PNG file in scenes/ and tests/golden/.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>

#include <rasterpipe/image/png_reader.hpp>
#include <rasterpipe/oiio/oiio_image_decoder.hpp>

namespace rasterpipe {
namespace {

namespace fs = std::filesystem;

// A PNG to write: its header fields and its samples (one per channel as stored, palette
// indices for a palette image), plus what it should decode to.
struct TestPng {
    std::string name;
    int width = 0, height = 0, colorType = PNG_COLOR_TYPE_RGB, bitDepth = 8;
    bool interlaced = false, gammaChunk = false;
    std::vector<unsigned> samples;
    std::vector<png_color> palette;
    std::vector<png_byte> paletteAlpha;  // tRNS for a palette image
    std::vector<unsigned> transparentKey;  // tRNS for grey (1 value) or RGB (3 values)
};

int storedChannels(int colorType) {
    switch (colorType) {
        case PNG_COLOR_TYPE_GRAY: case PNG_COLOR_TYPE_PALETTE: return 1;
        case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
        case PNG_COLOR_TYPE_RGB: return 3;
        default: return 4;
    }
}

void appendToString(png_structp png, png_bytep data, png_size_t length) {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

// Writes the PNG with libpng's full API (test code: an error here is a broken test and
// aborts through libpng's default handler).
std::string encode(const TestPng& t) {
    std::string bytes;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_set_write_fn(png, &bytes, appendToString, nullptr);
    png_set_IHDR(png, info, t.width, t.height, t.bitDepth, t.colorType,
                 t.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (!t.palette.empty()) png_set_PLTE(png, info, t.palette.data(), static_cast<int>(t.palette.size()));
    if (!t.paletteAlpha.empty()) {
        png_set_tRNS(png, info, t.paletteAlpha.data(), static_cast<int>(t.paletteAlpha.size()), nullptr);
    }
    if (!t.transparentKey.empty()) {
        png_color_16 key{};
        if (t.transparentKey.size() == 1) key.gray = static_cast<png_uint_16>(t.transparentKey[0]);
        else {
            key.red = static_cast<png_uint_16>(t.transparentKey[0]);
            key.green = static_cast<png_uint_16>(t.transparentKey[1]);
            key.blue = static_cast<png_uint_16>(t.transparentKey[2]);
        }
        png_set_tRNS(png, info, nullptr, 0, &key);
    }
    if (t.gammaChunk) png_set_gAMA(png, info, 1.0);  // says "linear"; readers of pixels ignore it
    png_write_info(png, info);
    // Pack the samples into rows as PNG stores them (PNG 1.2 §2.3: big-endian, sub-byte
    // samples packed from the most significant bit).
    const int channels = storedChannels(t.colorType);
    const std::size_t rowBits = static_cast<std::size_t>(t.width) * channels * t.bitDepth;
    std::vector<std::vector<png_byte>> rows(t.height, std::vector<png_byte>((rowBits + 7) / 8, 0));
    for (int y = 0; y < t.height; ++y) {
        for (int i = 0; i < t.width * channels; ++i) {
            unsigned v = t.samples[static_cast<std::size_t>(y) * t.width * channels + i];
            std::size_t bit = static_cast<std::size_t>(i) * t.bitDepth;
            if (t.bitDepth == 16) {
                rows[y][bit / 8] = static_cast<png_byte>(v >> 8);
                rows[y][bit / 8 + 1] = static_cast<png_byte>(v & 0xFF);
            } else {
                rows[y][bit / 8] |= static_cast<png_byte>(v << (8 - t.bitDepth - bit % 8));
            }
        }
    }
    std::vector<png_bytep> pointers;
    for (auto& row : rows) pointers.push_back(row.data());
    png_write_image(png, pointers.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return bytes;
}

// What the PNG decodes to, from the samples: palette entries looked up, sub-byte grey scaled
// to 8 bits (v × 255 / (2^depth − 1), libpng's bit replication), a tRNS key or palette
// alpha made an alpha channel, then v × (1/255) or v × (1/65535) (decoded_image.hpp).
DecodedImage expectedDecoding(const TestPng& t) {
    const int stored = storedChannels(t.colorType);
    const bool keyed = !t.transparentKey.empty(), paletteAlpha = !t.paletteAlpha.empty();
    DecodedImage image;
    image.width = t.width;
    image.height = t.height;
    image.channels = t.colorType == PNG_COLOR_TYPE_PALETTE ? (paletteAlpha ? 4 : 3) : stored + (keyed ? 1 : 0);
    const float eightBit = 1.0f / 255.0f, sixteenBit = 1.0f / 65535.0f;
    const float scale = t.bitDepth == 16 ? sixteenBit : eightBit;
    const unsigned maxSample = (1u << t.bitDepth) - 1;
    for (int p = 0; p < t.width * t.height; ++p) {
        const unsigned* s = &t.samples[static_cast<std::size_t>(p) * stored];
        if (t.colorType == PNG_COLOR_TYPE_PALETTE) {
            const png_color& c = t.palette[s[0]];
            for (unsigned v : {unsigned{c.red}, unsigned{c.green}, unsigned{c.blue}}) image.values.push_back(v * eightBit);
            if (paletteAlpha) {
                unsigned a = s[0] < t.paletteAlpha.size() ? t.paletteAlpha[s[0]] : 255u;
                image.values.push_back(a * eightBit);
            }
            continue;
        }
        bool transparent = keyed;
        for (int c = 0; c < stored; ++c) {
            if (keyed && s[c] != t.transparentKey[c]) transparent = false;
            unsigned v = t.bitDepth < 8 ? s[c] * 255u / maxSample : s[c];
            image.values.push_back((t.bitDepth < 8 ? eightBit : scale) * static_cast<float>(v));
        }
        if (keyed) image.values.push_back(transparent ? 0.0f : 1.0f);
    }
    return image;
}

std::vector<TestPng> testPngs() {
    std::mt19937 random(20240611);
    auto make = [&](std::string name, int width, int height, int colorType, int bitDepth) {
        TestPng t;
        t.name = std::move(name);
        t.width = width;
        t.height = height;
        t.colorType = colorType;
        t.bitDepth = bitDepth;
        const unsigned maxSample = (1u << bitDepth) - 1;
        const std::size_t count = static_cast<std::size_t>(width) * height * storedChannels(colorType);
        // Every value first (so 8 and 16 bits meet 0, 1, the largest and everything between
        // that fits), then random ones.
        for (std::size_t i = 0; i < count; ++i) {
            t.samples.push_back(i <= maxSample && maxSample < 4096 ? static_cast<unsigned>(i)
                                                                    : static_cast<unsigned>(random()) & maxSample);
        }
        return t;
    };
    std::vector<TestPng> all;
    for (int depth : {1, 2, 4, 8, 16}) all.push_back(make("grey" + std::to_string(depth), 61, 9, PNG_COLOR_TYPE_GRAY, depth));
    for (int depth : {8, 16}) {
        all.push_back(make("grey-alpha" + std::to_string(depth), 37, 11, PNG_COLOR_TYPE_GRAY_ALPHA, depth));
        all.push_back(make("rgb" + std::to_string(depth), 29, 13, PNG_COLOR_TYPE_RGB, depth));
        all.push_back(make("rgba" + std::to_string(depth), 23, 17, PNG_COLOR_TYPE_RGB_ALPHA, depth));
    }
    // 16-bit grey meets all 65536 values.
    all.push_back(make("grey16-every-value", 256, 256, PNG_COLOR_TYPE_GRAY, 16));
    for (std::size_t i = 0; i < all.back().samples.size(); ++i) all.back().samples[i] = static_cast<unsigned>(i);
    for (int depth : {1, 2, 4, 8}) {
        TestPng t = make("palette" + std::to_string(depth), 19, 7, PNG_COLOR_TYPE_PALETTE, depth);
        for (unsigned i = 0; i <= (1u << depth) - 1; ++i) {
            t.palette.push_back({static_cast<png_byte>(random()), static_cast<png_byte>(random()), static_cast<png_byte>(random())});
        }
        all.push_back(t);
        t.name += "-trns";
        for (unsigned i = 0; i < t.palette.size() / 2 + 1; ++i) t.paletteAlpha.push_back(static_cast<png_byte>(random()));
        all.push_back(t);
    }
    TestPng keyedGrey = make("grey8-trns-key", 31, 5, PNG_COLOR_TYPE_GRAY, 8);
    keyedGrey.transparentKey = {keyedGrey.samples[7]};
    all.push_back(keyedGrey);
    TestPng keyedRgb = make("rgb8-trns-key", 31, 5, PNG_COLOR_TYPE_RGB, 8);
    keyedRgb.samples[3 * 10 + 0] = keyedRgb.samples[0];
    keyedRgb.samples[3 * 10 + 1] = keyedRgb.samples[1];
    keyedRgb.samples[3 * 10 + 2] = keyedRgb.samples[2];
    keyedRgb.transparentKey = {keyedRgb.samples[0], keyedRgb.samples[1], keyedRgb.samples[2]};
    all.push_back(keyedRgb);
    TestPng interlaced = make("rgba8-adam7", 33, 21, PNG_COLOR_TYPE_RGB_ALPHA, 8);
    interlaced.interlaced = true;
    all.push_back(interlaced);
    TestPng interlacedGrey = make("grey4-adam7", 17, 19, PNG_COLOR_TYPE_GRAY, 4);
    interlacedGrey.interlaced = true;
    all.push_back(interlacedGrey);
    TestPng gamma = make("rgb8-gamma-chunk", 9, 9, PNG_COLOR_TYPE_RGB, 8);
    gamma.gammaChunk = true;
    all.push_back(gamma);
    all.push_back(make("one-pixel", 1, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8));
    return all;
}

// Bitwise, so that -0 and 0 or two NaNs would not pass for equal.
bool sameBits(const DecodedImage& a, const DecodedImage& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels || a.values.size() != b.values.size()) {
        return false;
    }
    return std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(float)) == 0;
}

std::string describe(const DecodedImage& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" + std::to_string(image.channels);
}

TEST(PngReader, EveryKindOfPngDecodesAsOpenImageIoDecodesIt) {
    for (const TestPng& t : testPngs()) {
        SCOPED_TRACE(t.name);
        const std::string bytes = encode(t);
        const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
        DecodedImage byLibpng = decodePngBytes(data, bytes.size());
        DecodedImage byOiio = decodeImageBytesWithOiio(data, bytes.size());
        DecodedImage expected = expectedDecoding(t);
        EXPECT_TRUE(sameBits(byLibpng, expected)) << "libpng: " << describe(byLibpng) << ", expected " << describe(expected);
        EXPECT_TRUE(sameBits(byOiio, expected)) << "OpenImageIO: " << describe(byOiio) << ", expected " << describe(expected);
        EXPECT_TRUE(sameBits(byLibpng, byOiio));
    }
}

TEST(PngReader, EveryPngOfTheScenesAndGoldenImagesDecodesAsOpenImageIoDecodesIt) {
    int files = 0;
    for (const char* folder : {"scenes", "tests/golden"}) {
        for (const auto& entry : fs::recursive_directory_iterator(fs::path(RASTERPIPE_SOURCE_DIR) / folder)) {
            if (entry.path().extension() != ".png") continue;
            SCOPED_TRACE(entry.path().string());
            std::ifstream in(entry.path(), std::ios::binary);
            std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
            DecodedImage byLibpng = decodePngBytes(data, bytes.size());
            EXPECT_GT(byLibpng.values.size(), 0u);
            EXPECT_TRUE(sameBits(byLibpng, decodeImageBytesWithOiio(data, bytes.size())));
            ++files;
        }
    }
    EXPECT_GE(files, 30) << "the scenes and golden images were not found";
}

TEST(PngReader, CorruptOrTruncatedPngIsAnErrorNotACrash) {
    TestPng t = testPngs()[2];
    const std::string bytes = encode(t);
    for (std::size_t length : {std::size_t{8}, std::size_t{20}, bytes.size() / 2, bytes.size() - 13}) {
        SCOPED_TRACE(length);
        EXPECT_THROW(decodePngBytes(reinterpret_cast<const unsigned char*>(bytes.data()), length), std::runtime_error);
    }
    std::string flipped = bytes;
    flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x55);  // inside IDAT: CRC or zlib fails
    EXPECT_THROW(decodePngBytes(reinterpret_cast<const unsigned char*>(flipped.data()), flipped.size()), std::runtime_error);
    const unsigned char jpeg[] = {0xFF, 0xD8, 0xFF, 0xE0};
    EXPECT_FALSE(isPngSignature(jpeg, sizeof jpeg));
    EXPECT_THROW(decodePngBytes(jpeg, sizeof jpeg), std::runtime_error);
}

}  // namespace
}  // namespace rasterpipe
