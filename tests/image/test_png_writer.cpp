// The PNG that libpng writes (image/png_writer.hpp) holds the same pixels as the one
// OpenImageIO writes (oiio/oiio_image_writer.hpp), and both hold the pixels given: each is
// read back with OpenImageIO as stored (8-bit, straight alpha) and compared byte for byte
// with the input. Every other format still goes to OpenImageIO (image/png_output.hpp).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/image/png_writer.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/oiio/oiio_image_writer.hpp>

namespace rasterpipe {
namespace {

namespace fs = std::filesystem;

class PngWriter : public ::testing::Test {
protected:
    void SetUp() override {
        scratch_ = fs::temp_directory_path() /
                   ("rasterpipe-png-writer-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(scratch_);
        fs::create_directories(scratch_);
    }
    void TearDown() override { fs::remove_all(scratch_); }
    fs::path scratch_;
};

// Every byte value in every channel, then random bytes (fixed seed): covers alpha 0 (where
// a writer that takes colour as premultiplied would zero or keep it) and alpha 1..254
// (where it would divide colour by alpha).
Srgb8Image makeTestImage(int width, int height, int channels, unsigned seed) {
    Srgb8Image image{width, height, channels, {}};
    image.bytes.resize(static_cast<std::size_t>(width) * height * channels);
    std::mt19937 random(seed);
    for (std::size_t i = 0; i < image.bytes.size(); ++i) {
        image.bytes[i] = i < 256 * static_cast<std::size_t>(channels)
                             ? static_cast<std::uint8_t>((i / channels + 37 * (i % channels)) % 256)
                             : static_cast<std::uint8_t>(random() & 0xFF);
    }
    return image;
}

struct ReadBack {
    int width = 0, height = 0, channels = 0;
    std::vector<std::uint8_t> bytes;
    std::string colorSpace, software;
};

ReadBack readBack(const fs::path& path) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // the bytes as stored, not premultiplied
    auto input = OIIO::ImageInput::open(path.string(), &config);
    if (!input) throw std::runtime_error("cannot open " + path.string() + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    ReadBack back{spec.width, spec.height, spec.nchannels, {}, "", ""};
    back.bytes.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, back.bytes.data())) {
        throw std::runtime_error("cannot read " + path.string() + ": " + input->geterror());
    }
    back.colorSpace = spec.get_string_attribute("oiio:ColorSpace");
    back.software = spec.get_string_attribute("Software");
    return back;
}

TEST_F(PngWriter, LibpngAndOpenImageIoWriteTheSamePixelsAsGiven) {
    struct Case {
        int width, height, channels;
    };
    for (Case c : {Case{1, 1, 3}, Case{1, 1, 4}, Case{256, 3, 3}, Case{256, 3, 4}, Case{17, 29, 4}, Case{64, 48, 3},
                   Case{300, 1, 1}, Case{300, 1, 2}, Case{5, 400, 4}}) {
        SCOPED_TRACE(std::to_string(c.width) + "x" + std::to_string(c.height) + ", " + std::to_string(c.channels) +
                     " channels");
        Srgb8Image image = makeTestImage(c.width, c.height, c.channels, static_cast<unsigned>(c.width * 131 + c.channels));
        const fs::path byLibpng = scratch_ / "libpng.png", byOiio = scratch_ / "oiio.png";
        writeSrgb8Png(byLibpng, image);
        writeSrgb8ImageWithOiio(byOiio, image);
        ReadBack a = readBack(byLibpng), b = readBack(byOiio);
        EXPECT_EQ(a.width, c.width);
        EXPECT_EQ(a.height, c.height);
        EXPECT_EQ(a.channels, c.channels);
        EXPECT_EQ(b.channels, c.channels);
        EXPECT_TRUE(a.bytes == image.bytes) << "libpng's PNG does not hold the pixels given";
        EXPECT_TRUE(b.bytes == image.bytes) << "OpenImageIO's PNG does not hold the pixels given";
        EXPECT_TRUE(a.bytes == b.bytes);
        // Both are tagged sRGB (libpng: the sRGB chunk, which OpenImageIO reads as sRGB).
        EXPECT_EQ(a.colorSpace, "sRGB");
        EXPECT_EQ(b.colorSpace, "sRGB");
        EXPECT_EQ(a.software, "rasterpipe");
        EXPECT_EQ(b.software, "rasterpipe");
    }
}

TEST_F(PngWriter, PngExtensionInAnyCaseGoesToLibpngOthersToOpenImageIo) {
    Srgb8Image image = makeTestImage(33, 7, 4, 7);
    // Only OpenImageIO's PNG writer adds its private "oiio:ColorSpace" text chunk, so the
    // raw file tells which writer made it.
    auto fileHas = [](const fs::path& path, const std::string& needle) {
        std::ifstream in(path, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        return bytes.find(needle) != std::string::npos;
    };
    for (const char* name : {"upper.PNG", "lower.png"}) {
        writeSrgb8Image(scratch_ / name, image);
        EXPECT_FALSE(fileHas(scratch_ / name, "oiio:ColorSpace")) << name << " was not written by libpng";
        EXPECT_TRUE(readBack(scratch_ / name).bytes == image.bytes);
    }
    writeSrgb8ImageWithOiio(scratch_ / "control.png", image);
    EXPECT_TRUE(fileHas(scratch_ / "control.png", "oiio:ColorSpace")) << "the check above tells the writers apart";
    for (const char* name : {"image.tif", "image.bmp"}) {
        writeSrgb8Image(scratch_ / name, image);
        ReadBack back = readBack(scratch_ / name);
        EXPECT_EQ(back.width, 33);
        EXPECT_EQ(back.channels, 4);
        EXPECT_TRUE(back.bytes == image.bytes) << name;
    }
}

TEST_F(PngWriter, UnwritableFileIsAnInputErrorAndLeavesNothing) {
    Srgb8Image image = makeTestImage(4, 4, 3, 1);
    EXPECT_THROW(writeSrgb8Png(scratch_ / "no-such-directory" / "x.png", image), InputError);
    // A directory where the file should go: the rename fails, the temporary is removed.
    fs::create_directories(scratch_ / "taken.png" / "inside");
    EXPECT_THROW(writeSrgb8Png(scratch_ / "taken.png", image), InputError);
    for (const auto& entry : fs::directory_iterator(scratch_)) EXPECT_EQ(entry.path().filename(), "taken.png");
    Srgb8Image inconsistent{4, 4, 3, std::vector<std::uint8_t>(10)};
    EXPECT_THROW(writeSrgb8Png(scratch_ / "bad.png", inconsistent), InputError);
    EXPECT_FALSE(fs::exists(scratch_ / "bad.png"));
}

}  // namespace
}  // namespace rasterpipe
