// The difference and side-by-side pictures, and that they are written atomically.
#include <array>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include <OpenImageIO/imagebufalgo.h>

#include <rasterpipe/compare/difference_picture.hpp>
#include <rasterpipe/compare/display_image.hpp>
#include <rasterpipe/compare/image_comparison.hpp>
#include <rasterpipe/compare/image_output.hpp>
#include <rasterpipe/compare/side_by_side.hpp>
#include <rasterpipe/io/input_error.hpp>

#include "test_images.hpp"

namespace rasterpipe::compare {
namespace {

using testing::makeImage;

std::array<float, 3> pixelAt(const OIIO::ImageBuf& image, int x, int y) {
    std::array<float, 3> p{};
    image.getpixel(x, y, p.data(), 3);
    return p;
}

// Identical images: every pixel is the expected image's Rec. 709 luma times kDimming, grey.
TEST(DifferencePicture, IdenticalImagesGiveTheDimmedExpectedImage) {
    OIIO::ImageBuf a = makeImage(40, 40, 3, [](int x, int, int c) { return c == 0 ? x / 40.0f : 0.5f; });
    OIIO::ImageBuf d = makeDifferencePicture(a, a, Thresholds{});
    ASSERT_EQ(d.spec().nchannels, 3);
    for (int x : {0, 13, 39}) {
        float luma = 0.2126f * (x / 40.0f) + 0.7152f * 0.5f + 0.0722f * 0.5f;
        std::array<float, 3> p = pixelAt(d, x, 7);
        EXPECT_NEAR(p[0], kDimming * luma, 1e-6);
        EXPECT_NEAR(p[1], kDimming * luma, 1e-6);
        EXPECT_NEAR(p[2], kDimming * luma, 1e-6);
    }
}

float encodeSRGB(float v) { return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f; }

// A failing pixel is painted opaque with turbo at kHeatHigh (the worst), and framed in white.
TEST(DifferencePicture, TheWorstPixelIsPaintedAndFramed) {
    OIIO::ImageBuf expected = makeImage(64, 64, 3, [](int, int, int) { return 0.5f; });
    OIIO::ImageBuf actual = makeImage(64, 64, 3, [](int x, int y, int) { return x == 30 && y == 20 ? 1.0f : 0.5f; });
    OIIO::ImageBuf d = makeDifferencePicture(actual, expected, Thresholds{});
    // Turbo at kHeatHigh, from OpenImageIO's colour map of a one-pixel image, sRGB-encoded.
    OIIO::ImageBuf one = makeImage(1, 1, 1, [](int, int, int) { return kHeatHigh; });
    std::array<float, 3> hot = pixelAt(OIIO::ImageBufAlgo::color_map(one, 0, "turbo"), 0, 0);
    std::array<float, 3> p = pixelAt(d, 30, 20);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], encodeSRGB(hot[k]), 1e-5);
    EXPECT_GT(p[0], 0.7f);  // reads as red
    const int radius = kMarkerMinimumRadius;  // min(64, 64) / 32 = 2 < 3
    EXPECT_EQ(pixelAt(d, 30 + radius, 20), (std::array<float, 3>{1, 1, 1}));
    EXPECT_EQ(pixelAt(d, 30 - radius, 20 - radius), (std::array<float, 3>{1, 1, 1}));
    std::array<float, 3> inside = pixelAt(d, 31, 20);
    EXPECT_NEAR(inside[0], kDimming * 0.5f, 1e-6);  // untouched grey between pixel and frame
}

// Side by side: expected | actual | difference, each panel where the layout puts it.
TEST(SideBySide, PlacesThePanelsLeftToRight) {
    const int w = 12, h = 9;
    OIIO::ImageBuf expected = makeImage(w, h, 3, [](int, int, int) { return 0.1f; });
    OIIO::ImageBuf actual = makeImage(w, h, 3, [](int, int, int) { return 0.6f; });
    OIIO::ImageBuf difference = makeImage(w, h, 3, [](int, int, int c) { return c == 2 ? 1.0f : 0.0f; });
    OIIO::ImageBuf s = makeSideBySide(expected, actual, difference);
    EXPECT_EQ(s.spec().width, 3 * w + 2 * kGutterPixels);
    EXPECT_EQ(s.spec().height, h);
    EXPECT_NEAR(pixelAt(s, 0, 0)[0], 0.1f, 1e-6);
    EXPECT_NEAR(pixelAt(s, w, 0)[0], kGutterGrey, 1e-6);
    EXPECT_NEAR(pixelAt(s, w + kGutterPixels, 4)[0], 0.6f, 1e-6);
    EXPECT_NEAR(pixelAt(s, 2 * (w + kGutterPixels) + w - 1, h - 1)[2], 1.0f, 1e-6);
}

// Alpha is shown over a checkerboard: transparent black shows the board, opaque shows colour.
TEST(SideBySide, ShowsAlphaOverACheckerboard) {
    OIIO::ImageBuf rgba = makeImage(16, 16, 4, [](int x, int, int c) { return c == 3 ? (x < 8 ? 0.0f : 1.0f) : 0.0f; });
    OIIO::ImageBuf s = makeSideBySide(rgba, rgba, makeImage(16, 16, 3, [](int, int, int) { return 0.0f; }));
    EXPECT_NEAR(pixelAt(s, 0, 0)[0], kCheckerLight, 1e-6);
    EXPECT_NEAR(pixelAt(s, 0, kCheckerSquarePixels)[0], kCheckerDark, 1e-6);
    EXPECT_NEAR(pixelAt(s, 12, 0)[0], 0.0f, 1e-6);
}

TEST(ImageOutput, WritesAPngAndLeavesNoTemporaryBehind) {
    std::filesystem::path dir = testing::scratchDirectory("ImageOutput");
    OIIO::ImageBuf image = makeImage(5, 3, 3, [](int x, int, int) { return testing::byteValue(x * 50); });
    writePngAtomically(dir / "out.png", image);
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename(), "out.png");
        ++files;
    }
    EXPECT_EQ(files, 1);
    ImageComparison c = compareImageFiles(dir / "out.png", dir / "out.png", Thresholds{});
    EXPECT_EQ(c.width, 5);
    float value[3];
    readImageForComparison(dir / "out.png").getpixel(4, 0, value, 3);
    EXPECT_FLOAT_EQ(value[0], testing::byteValue(200));
}

TEST(ImageOutput, AMissingDirectoryIsAnInputErrorAndWritesNothing) {
    std::filesystem::path dir = testing::scratchDirectory("ImageOutputMissing");
    OIIO::ImageBuf image = makeImage(2, 2, 3, [](int, int, int) { return 0.0f; });
    EXPECT_THROW(writePngAtomically(dir / "no" / "out.png", image), InputError);
    EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

TEST(ImageOutput, EncodesAPngInMemory) {
    std::string png = encodePng(makeImage(3, 2, 3, [](int, int, int) { return 1.0f; }));
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));  // PNG signature, ISO 15948 §5.2
}

}  // namespace
}  // namespace rasterpipe::compare
