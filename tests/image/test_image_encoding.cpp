// The outputs beyond 8-bit sRGB (image/image_encoding.hpp, png_output.hpp writeImage): each
// file is read back with OpenImageIO as stored and its values checked against numbers
// computed here: a 16-bit PNG holds round(sRGB(v) · 65535), not an 8-bit value scaled up;
// an OpenEXR holds the linear values (not sRGB-encoded, not clamped) as half or float, colour
// premultiplied by alpha; alpha 0 survives where nothing was drawn; a depth a format cannot
// hold is an InputError.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include <rasterpipe/image/image_encoding.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {
namespace {

namespace fs = std::filesystem;

class ImageEncodingTest : public ::testing::Test {
protected:
    void SetUp() override {
        scratch_ = fs::temp_directory_path() / ("rasterpipe-image-encoding-" +
                                                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(scratch_);
        fs::create_directories(scratch_);
    }
    void TearDown() override { fs::remove_all(scratch_); }
    fs::path scratch_;
};

// Four pixels: linear 0.5 grey (opaque), 2.0 (over 1: clamped in PNG, kept in EXR), a
// half-transparent colour, and nothing drawn (alpha 0).
LinearImage testImage() {
    LinearImage image;
    image.width = 4;
    image.height = 1;
    image.pixels = {{0.5f, 0.5f, 0.5f, 1}, {2, 2, 2, 1}, {1, 0.5f, 0.25f, 0.5f}, {0, 0, 0, 0}};
    return image;
}

// IEC 61966-2-1, restated.
double srgb(double linear) {
    linear = std::min(std::max(linear, 0.0), 1.0);
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

struct ReadBack {
    OIIO::ImageSpec spec;
    std::vector<float> values;     // as FLOAT
    std::vector<unsigned short> words;  // as UINT16 (PNG only)
};

ReadBack readBack(const fs::path& path, bool asWords) {
    // As stored: OpenImageIO's PNG reader would otherwise premultiply straight alpha.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    ReadBack r;
    r.spec = in->spec();
    const std::size_t n = static_cast<std::size_t>(r.spec.width) * r.spec.height * r.spec.nchannels;
    if (asWords) {
        r.words.resize(n);
        EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::UINT16, r.words.data()));
    } else {
        r.values.resize(n);
        EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::FLOAT, r.values.data()));
    }
    return r;
}

TEST_F(ImageEncodingTest, SixteenBitPngHoldsSixteenBitSrgbValues) {
    const fs::path path = scratch_ / "out.png";
    writeImage(path, testImage(), imageEncodingFor(path, 16, true));
    ReadBack r = readBack(path, true);
    ASSERT_EQ(r.spec.format, OIIO::TypeDesc::UINT16);
    ASSERT_EQ(r.spec.nchannels, 4);
    const unsigned short grey = static_cast<unsigned short>(std::lround(srgb(0.5) * 65535));  // 48192
    EXPECT_EQ(r.words[0], grey);
    // Not an 8-bit value widened: round(sRGB(0.5) · 255) · 257 = 48316.
    EXPECT_NE(r.words[0], static_cast<unsigned short>(std::lround(srgb(0.5) * 255) * 257));
    EXPECT_EQ(r.words[3], 65535);
    EXPECT_EQ(r.words[4], 65535);  // 2.0 clamped
    // Straight alpha, as PNG stores it: the colour is not divided or multiplied by alpha.
    EXPECT_EQ(r.words[8 + 1], static_cast<unsigned short>(std::lround(srgb(0.5) * 65535)));
    EXPECT_EQ(r.words[8 + 3], 32768);  // round(0.5 · 65535)
    EXPECT_EQ(r.words[12 + 3], 0);     // nothing drawn: alpha 0
}

TEST_F(ImageEncodingTest, OpenExrIsLinearHalfByDefaultAndFloatAt32Bits) {
    for (int depth : {0, 32}) {
        const fs::path path = scratch_ / ("out" + std::to_string(depth) + ".exr");
        writeImage(path, testImage(), imageEncodingFor(path, depth, true));
        ReadBack r = readBack(path, false);
        EXPECT_EQ(r.spec.format, depth == 32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF);
        ASSERT_EQ(r.spec.nchannels, 4);
        EXPECT_EQ(r.values[0], 0.5f);  // linear, not sRGB-encoded (0.7354)
        EXPECT_EQ(r.values[4], 2.0f);  // not clamped
        // OpenEXR's premultiplied alpha: (1, 0.5, 0.25) at alpha 0.5 is stored (0.5, 0.25, 0.125).
        EXPECT_EQ(r.values[8], 0.5f);
        EXPECT_EQ(r.values[9], 0.25f);
        EXPECT_EQ(r.values[10], 0.125f);
        EXPECT_EQ(r.values[11], 0.5f);
        EXPECT_EQ(r.values[15], 0.0f);
    }
}

TEST_F(ImageEncodingTest, WithoutAlphaThreeChannels) {
    const fs::path path = scratch_ / "out.exr";
    writeImage(path, testImage(), imageEncodingFor(path, 0, false));
    ReadBack r = readBack(path, false);
    EXPECT_EQ(r.spec.nchannels, 3);
    EXPECT_EQ(r.values[6], 1.0f);  // pixel 2's colour as is, not premultiplied
}

TEST_F(ImageEncodingTest, DepthsAFormatCannotHoldAreRefused) {
    EXPECT_THROW(imageEncodingFor("a.png", 32, false), InputError);
    EXPECT_THROW(imageEncodingFor("a.exr", 8, false), InputError);
    EXPECT_THROW(imageEncodingFor("a.png", 12, false), InputError);
    EXPECT_EQ(imageEncodingFor("A.EXR", 0, false).format, SampleFormat::Half);
    EXPECT_EQ(imageEncodingFor("a.png", 0, false).format, SampleFormat::Unorm8);
}

// A write that cannot happen leaves nothing behind and says which file.
TEST_F(ImageEncodingTest, AFailedWriteLeavesNoFile) {
    const fs::path path = scratch_ / "missing-folder" / "out.exr";
    try {
        writeImage(path, testImage(), imageEncodingFor(path, 0, false));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("out.exr"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace rasterpipe
