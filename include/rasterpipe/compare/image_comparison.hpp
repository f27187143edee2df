// Comparing two images pixel by pixel, as golden-image tests do: reading them as floats,
// checking they can be compared at all, and the numbers a verdict and a reader need (pixels
// over the thresholds, the worst pixel, mean error, RMSE, PSNR, mean SSIM).
//
// Values: every channel is read as a float in 0..1 exactly as stored (an 8-bit v is v/255, a
// 16-bit v is v/65535; no sRGB decoding, alpha not premultiplied), and all channels are
// compared, alpha included. Only the first subimage is read.
//
// Not here: the verdict rule (thresholds.hpp), SSIM itself (ssim.hpp), pictures of the
// difference (difference_picture.hpp) and printing (summary.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include <rasterpipe/compare/thresholds.hpp>

namespace rasterpipe::compare {

// Reads `path` into float pixels. Throws InputError(path, "", why) when the file is missing,
// unreadable or not an image.
OIIO::ImageBuf readImageForComparison(const std::filesystem::path& path);

// Throws InputError when the two cannot be compared, saying which way they differ:
// "the images differ in size: ACTUAL is 64x48, EXPECTED is 64x64" or in channel count
// ("ACTUAL has 4 channels (R,G,B,A), EXPECTED has 3 (R,G,B)").
void requireComparable(const OIIO::ImageBuf& actual, const std::string& actualName,
                       const OIIO::ImageBuf& expected, const std::string& expectedName);

struct ImageComparison {
    int width = 0;
    int height = 0;
    std::vector<std::string> channelNames;
    Thresholds thresholds;
    ThresholdCounts counts;     // pixels, pixels over fail / warn, max error
    Verdict verdict = Verdict::Pass;
    // The worst channel of the worst pixel; absent when the images are identical.
    std::optional<int> maxX, maxY, maxChannel;
    double meanError = 0.0;     // mean absolute difference over every channel of every pixel
    double rmse = 0.0;          // root mean square difference, same population
    double psnr = kInfinity;    // 20 log10(1 / RMSE) dB, peak 1.0; infinite when identical
    std::optional<double> ssim;  // mean SSIM of the luminance; absent below 11x11 pixels

    double percentOverFail() const;
    double percentOverWarn() const;
};

// Compares two comparable images (requireComparable first) with OpenImageIO's
// ImageBufAlgo::compare, which counts a pixel once however many of its channels are over.
ImageComparison compareImages(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                              const Thresholds& thresholds);

// Reads, checks and compares two files; the InputErrors of the steps above propagate.
ImageComparison compareImageFiles(const std::filesystem::path& actual, const std::filesystem::path& expected,
                                  const Thresholds& thresholds);

}  // namespace rasterpipe::compare
