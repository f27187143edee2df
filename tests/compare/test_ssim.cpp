// SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) against a closed form, a direct evaluation of
// the paper's definitions, and the ranking of the paper's Fig. 2.
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>

#include <gtest/gtest.h>

#include <OpenImageIO/imagebufalgo.h>

#include <rasterpipe/compare/ssim.hpp>

#include "test_images.hpp"

namespace rasterpipe::compare {
namespace {

using testing::makeImage;

LuminanceImage grey(int width, int height, const std::function<double(int, int)>& value) {
    LuminanceImage image{width, height, std::vector<double>(static_cast<std::size_t>(width) * height)};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) image.values[static_cast<std::size_t>(y) * width + x] = value(x, y);
    return image;
}

double at(const LuminanceImage& image, int x, int y) { return image.values[static_cast<std::size_t>(y) * image.width + x]; }

// A texture with edges and smooth parts, values well inside 0..1 so no change below clips.
double texture(int x, int y) {
    double v = 0.5 + 0.12 * std::sin(0.45 * x) * std::cos(0.3 * y) + 0.06 * std::sin(1.7 * x + 0.9 * y);
    if ((x / 12 + y / 12) % 2 == 0) v += 0.08;
    return v;
}

double meanSquaredError(const LuminanceImage& a, const LuminanceImage& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.values.size(); ++i) sum += (a.values[i] - b.values[i]) * (a.values[i] - b.values[i]);
    return sum / static_cast<double>(a.values.size());
}

TEST(SSIM, IdenticalImagesScoreOne) {
    LuminanceImage a = grey(32, 32, texture);
    EXPECT_NEAR(*meanSSIM(a, a), 1.0, 1e-12);
}

// Two constant images: both variances and the covariance are zero, so eq. (13) reduces to
// (2ab + C1) / (a² + b² + C1), the same at every window position.
TEST(SSIM, ConstantImagesMatchTheClosedForm) {
    const double a = 0.3, b = 0.5, c1 = 0.01 * 0.01;
    double expected = (2 * a * b + c1) / (a * a + b * b + c1);
    EXPECT_NEAR(*meanSSIM(grey(20, 15, [&](int, int) { return a; }), grey(20, 15, [&](int, int) { return b; })), expected,
                1e-9);
}

// The paper's definitions evaluated directly, one 11x11 window at a time, with the Gaussian
// weights normalised over the 2-D window and the covariance as Σ w (x - μx)(y - μy).
TEST(SSIM, AgreesWithADirectEvaluationOfThePaper) {
    LuminanceImage a = grey(17, 14, texture);
    LuminanceImage b = grey(17, 14, [](int x, int y) { return texture(x, y) * 0.8 + 0.05 * ((x * 7 + y * 3) % 5) / 5.0; });
    double weights[11][11], total = 0.0;
    for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) total += weights[i][j] = std::exp(-((i - 5) * (i - 5) + (j - 5) * (j - 5)) / (2 * 1.5 * 1.5));
    const double c1 = 0.0001, c2 = 0.0009;
    double sum = 0.0;
    int windows = 0;
    for (int y0 = 0; y0 + 11 <= a.height; ++y0) {
        for (int x0 = 0; x0 + 11 <= a.width; ++x0) {
            double ma = 0, mb = 0;
            for (int i = 0; i < 11; ++i)
                for (int j = 0; j < 11; ++j) {
                    ma += weights[i][j] / total * at(a, x0 + j, y0 + i);
                    mb += weights[i][j] / total * at(b, x0 + j, y0 + i);
                }
            double va = 0, vb = 0, cov = 0;
            for (int i = 0; i < 11; ++i)
                for (int j = 0; j < 11; ++j) {
                    double w = weights[i][j] / total, da = at(a, x0 + j, y0 + i) - ma, db = at(b, x0 + j, y0 + i) - mb;
                    va += w * da * da;
                    vb += w * db * db;
                    cov += w * da * db;
                }
            sum += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
            ++windows;
        }
    }
    EXPECT_EQ(windows, 7 * 4);
    EXPECT_NEAR(*meanSSIM(a, b), sum / windows, 1e-10);
}

TEST(SSIM, IsSymmetric) {
    LuminanceImage a = grey(24, 24, texture);
    LuminanceImage b = grey(24, 24, [](int x, int y) { return texture(y, x); });
    EXPECT_DOUBLE_EQ(*meanSSIM(a, b), *meanSSIM(b, a));
}

TEST(SSIM, IsAbsentBelowTheWindowSize) {
    EXPECT_FALSE(meanSSIM(grey(10, 40, texture), grey(10, 40, texture)).has_value());
    EXPECT_TRUE(meanSSIM(grey(11, 11, texture), grey(11, 11, texture)).has_value());
}

// Luminance of RGB uses the rgb2gray weights of the reference code: pure green at 1 is 0.587.
TEST(SSIM, LuminanceUsesRec601Weights) {
    LuminanceImage y = luminanceOf(makeImage(2, 1, 4, [](int, int, int c) { return c == 1 || c == 3 ? 1.0f : 0.0f; }));
    EXPECT_NEAR(y.values[0], 0.587, 1e-7);
}

// Wang et al. 2004, Fig. 2: at (nearly) equal MSE, SSIM ranks a mean luminance shift above a
// contrast stretch, above impulsive salt-and-pepper noise, above Gaussian blur (0.988, 0.913,
// 0.840, 0.694 on "Einstein"). The same distortions, made here to the blur's MSE on a
// synthetic texture, must come out in the same order.
TEST(SSIM, RanksDistortionsOfEqualMSEInThePublishedOrder) {
    const int size = 96;
    OIIO::ImageBuf original = makeImage(size, size, 1, [](int x, int y, int) { return static_cast<float>(texture(x, y)); });
    LuminanceImage reference = luminanceOf(original);

    // Gaussian blur with OpenImageIO's own kernel (sigma about 1.5: a 9-pixel-wide kernel).
    OIIO::ImageBuf kernel = OIIO::ImageBufAlgo::make_kernel("gaussian", 9.0f, 9.0f);
    LuminanceImage blurred = luminanceOf(OIIO::ImageBufAlgo::convolve(original, kernel));
    const double mse = meanSquaredError(reference, blurred);
    ASSERT_GT(mse, 1e-4);

    // Mean shift and contrast stretch of exactly that MSE: x + d with d² = MSE, and
    // m + k (x - m) with (k - 1)² var = MSE.
    const double shift = std::sqrt(mse);
    LuminanceImage shifted = reference;
    for (double& v : shifted.values) v += shift;
    double mean = 0.0, variance = 0.0;
    for (double v : reference.values) mean += v;
    mean /= static_cast<double>(reference.values.size());
    for (double v : reference.values) variance += (v - mean) * (v - mean);
    variance /= static_cast<double>(reference.values.size());
    const double k = 1.0 + std::sqrt(mse / variance);
    LuminanceImage stretched = reference;
    for (double& v : stretched.values) v = mean + k * (v - mean);

    // Salt and pepper: pixels chosen by a fixed generator set to 0 or 1 until the MSE reaches
    // the blur's.
    LuminanceImage noisy = reference;
    std::uint32_t state = 12345;
    double squaredErrors = 0.0;
    const double target = mse * static_cast<double>(noisy.values.size());
    while (squaredErrors < target) {
        state = state * 1664525u + 1013904223u;  // Numerical Recipes' LCG
        std::size_t i = (state >> 8) % noisy.values.size();
        if (noisy.values[i] != reference.values[i]) continue;
        noisy.values[i] = (state & 1u) ? 1.0 : 0.0;
        squaredErrors += (noisy.values[i] - reference.values[i]) * (noisy.values[i] - reference.values[i]);
    }
    // One impulse is at most 0.36 of squared error: the MSEs agree to well under 1%.
    ASSERT_NEAR(meanSquaredError(reference, noisy) / mse, 1.0, 0.01);
    ASSERT_NEAR(meanSquaredError(reference, stretched) / mse, 1.0, 1e-9);

    double ssimShift = *meanSSIM(reference, shifted);
    double ssimStretch = *meanSSIM(reference, stretched);
    double ssimNoise = *meanSSIM(reference, noisy);
    double ssimBlur = *meanSSIM(reference, blurred);
    RecordProperty("ssim_mean_shift", std::to_string(ssimShift));
    RecordProperty("ssim_contrast_stretch", std::to_string(ssimStretch));
    RecordProperty("ssim_impulse_noise", std::to_string(ssimNoise));
    RecordProperty("ssim_blur", std::to_string(ssimBlur));
    std::cout << "MSE " << mse << ": SSIM mean shift " << ssimShift << ", contrast stretch " << ssimStretch
              << ", impulse noise " << ssimNoise << ", blur " << ssimBlur << "\n";
    EXPECT_GT(ssimShift, ssimStretch);
    EXPECT_GT(ssimStretch, ssimNoise);
    EXPECT_GT(ssimNoise, ssimBlur);
}

}  // namespace
}  // namespace rasterpipe::compare
