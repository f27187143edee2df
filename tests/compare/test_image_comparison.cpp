// compareImages against numbers worked out by hand for small images.
#include <cmath>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include <rasterpipe/compare/image_comparison.hpp>
#include <rasterpipe/io/input_error.hpp>

#include "test_images.hpp"

namespace rasterpipe::compare {
namespace {

using testing::byteValue;
using testing::makeImage;
using testing::makePicture;

TEST(ImageComparison, IdenticalImagesPass) {
    OIIO::ImageBuf a = makePicture(32, 24);
    ImageComparison c = compareImages(a, a, Thresholds{});
    EXPECT_EQ(c.verdict, Verdict::Pass);
    EXPECT_EQ(c.counts.pixels, 32u * 24u);
    EXPECT_EQ(c.counts.pixelsOverFail, 0u);
    EXPECT_EQ(c.counts.maxError, 0.0);
    EXPECT_FALSE(c.maxX.has_value());
    EXPECT_EQ(c.meanError, 0.0);
    EXPECT_TRUE(std::isinf(c.psnr));
    ASSERT_TRUE(c.ssim.has_value());
    EXPECT_DOUBLE_EQ(*c.ssim, 1.0);
}

// One pixel of a 16x16 RGB image changed by 0.5 in G: by hand, mean error = 0.5 / (256 * 3),
// RMSE = sqrt(0.25 / 768), PSNR = 20 log10(1 / RMSE).
TEST(ImageComparison, OnePixelChangeIsCountedAndLocated) {
    OIIO::ImageBuf expected = makeImage(16, 16, 3, [](int, int, int) { return 0.25f; });
    OIIO::ImageBuf actual = makeImage(16, 16, 3, [](int x, int y, int c) {
        return (x == 5 && y == 9 && c == 1) ? 0.75f : 0.25f;
    });
    ImageComparison c = compareImages(actual, expected, Thresholds{});
    EXPECT_EQ(c.verdict, Verdict::Fail);
    EXPECT_EQ(c.counts.pixelsOverFail, 1u);
    EXPECT_EQ(c.counts.pixelsOverWarn, 1u);
    EXPECT_NEAR(c.counts.maxError, 0.5, 1e-7);
    ASSERT_TRUE(c.maxX && c.maxY && c.maxChannel);
    EXPECT_EQ(*c.maxX, 5);
    EXPECT_EQ(*c.maxY, 9);
    EXPECT_EQ(c.channelNames.at(static_cast<std::size_t>(*c.maxChannel)), "G");
    const double values = 16.0 * 16.0 * 3.0;
    EXPECT_NEAR(c.meanError, 0.5 / values, 1e-9);
    EXPECT_NEAR(c.rmse, std::sqrt(0.25 / values), 1e-9);
    EXPECT_NEAR(c.psnr, 20.0 * std::log10(1.0 / std::sqrt(0.25 / values)), 1e-6);
    EXPECT_NEAR(c.percentOverFail(), 100.0 / 256.0, 1e-12);
}

// "Pixels over threshold" counts a pixel once however many of its channels are over.
TEST(ImageComparison, APixelWithSeveralChannelsOverCountsOnce) {
    OIIO::ImageBuf expected = makeImage(4, 4, 4, [](int, int, int) { return 0.5f; });
    OIIO::ImageBuf actual = makeImage(4, 4, 4, [](int x, int y, int) { return (x == 1 && y == 1) ? 0.0f : 0.5f; });
    ImageComparison c = compareImages(actual, expected, Thresholds{});
    EXPECT_EQ(c.counts.pixelsOverFail, 1u);
}

// The case: a one-pixel change fails at --hardfail and passes within --failpercent.
TEST(ImageComparison, OnePixelChangeFailsAtHardFailAndPassesWithinFailPercent) {
    OIIO::ImageBuf expected = makeImage(10, 10, 3, [](int, int, int) { return 0.5f; });
    OIIO::ImageBuf actual = makeImage(10, 10, 3, [](int x, int y, int) { return (x == 3 && y == 3) ? 0.9f : 0.5f; });
    Thresholds within;
    within.failPercent = 1.0;  // 1 pixel of 100 is exactly 1%: allowed
    within.warnPercent = 1.0;
    EXPECT_EQ(compareImages(actual, expected, within).verdict, Verdict::Pass);
    Thresholds hard = within;
    hard.hardFail = 0.2;  // the pixel is off by 0.4
    EXPECT_EQ(compareImages(actual, expected, hard).verdict, Verdict::Fail);
}

// 8-bit values map to v / 255 as stored: 51 is 0.2, one step is 1/255.
TEST(ImageComparison, EightBitValuesMapToZeroToOne) {
    std::filesystem::path dir = testing::scratchDirectory("EightBit");
    testing::writeImage(dir / "a.png", makeImage(2, 2, 3, [](int, int, int) { return byteValue(51); }));
    testing::writeImage(dir / "b.png", makeImage(2, 2, 3, [](int x, int, int) { return byteValue(x == 0 ? 52 : 51); }));
    OIIO::ImageBuf a = readImageForComparison(dir / "a.png");
    float value[3];
    a.getpixel(0, 0, value, 3);
    EXPECT_FLOAT_EQ(value[0], 0.2f);
    ImageComparison c = compareImageFiles(dir / "b.png", dir / "a.png", Thresholds{});
    EXPECT_NEAR(c.counts.maxError, 1.0 / 255.0, 1e-6);
    EXPECT_EQ(c.counts.pixelsOverFail, 2u);
    Thresholds oneStep;
    oneStep.fail = oneStep.warn = 1.0 / 255.0 + 1e-6;
    EXPECT_EQ(compareImageFiles(dir / "b.png", dir / "a.png", oneStep).verdict, Verdict::Pass);
}

// Straight alpha is kept as stored: a colour change under alpha 0 is still a change.
TEST(ImageComparison, AlphaIsNotPremultiplied) {
    std::filesystem::path dir = testing::scratchDirectory("Alpha");
    testing::writeImage(dir / "a.png", makeImage(2, 2, 4, [](int, int, int c) { return c == 3 ? 0.0f : 0.2f; }));
    testing::writeImage(dir / "b.png", makeImage(2, 2, 4, [](int, int, int c) { return c == 3 ? 0.0f : 0.6f; }));
    ImageComparison c = compareImageFiles(dir / "a.png", dir / "b.png", Thresholds{});
    EXPECT_NEAR(c.counts.maxError, byteValue(153) - byteValue(51), 1e-6);
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& error) {
        return error.what();
    }
    return "(no InputError)";
}

TEST(ImageComparison, SizeMismatchSaysWhichSizes) {
    OIIO::ImageBuf a = makeImage(64, 48, 3, [](int, int, int) { return 0.0f; });
    OIIO::ImageBuf b = makeImage(64, 64, 3, [](int, int, int) { return 0.0f; });
    EXPECT_EQ(messageOf([&] { requireComparable(a, "out.png", b, "ref.png"); }),
              "the images differ in size: out.png is 64x48, ref.png is 64x64");
}

TEST(ImageComparison, ChannelMismatchSaysWhichChannels) {
    OIIO::ImageBuf a = makeImage(8, 8, 4, [](int, int, int) { return 0.0f; });
    OIIO::ImageBuf b = makeImage(8, 8, 3, [](int, int, int) { return 0.0f; });
    EXPECT_EQ(messageOf([&] { requireComparable(a, "out.png", b, "ref.png"); }),
              "the images differ in channel count: out.png has 4 channels (R,G,B,A), ref.png has 3 channels (R,G,B)");
}

TEST(ImageComparison, OriginMismatchIsAnInputError) {
    OIIO::ImageBuf a = makeImage(8, 8, 3, [](int, int, int) { return 0.0f; });
    OIIO::ImageBuf b = makeImage(8, 8, 3, [](int, int, int) { return 0.0f; });
    b.set_origin(2, 0);
    EXPECT_EQ(messageOf([&] { requireComparable(a, "out.exr", b, "ref.exr"); }),
              "the images differ in data window origin: out.exr starts at (0, 0), ref.exr at (2, 0)");
}

TEST(ImageComparison, UnreadableFilesAreInputErrors) {
    std::filesystem::path dir = testing::scratchDirectory("Unreadable");
    EXPECT_EQ(messageOf([&] { readImageForComparison(dir / "none.png"); }), (dir / "none.png").string() + ": no such file");
    {
        std::ofstream junk(dir / "junk.png");
        junk << "not a PNG";
    }
    std::string message = messageOf([&] { readImageForComparison(dir / "junk.png"); });
    EXPECT_EQ(message.rfind((dir / "junk.png").string() + ": cannot read the image", 0), 0u) << message;
}

}  // namespace
}  // namespace rasterpipe::compare
