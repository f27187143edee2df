#include <rasterpipe/compare/image_comparison.hpp>

#include <cmath>
#include <system_error>

#include <OpenImageIO/imagebufalgo.h>

#include <rasterpipe/compare/ssim.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::compare {

namespace {

std::string describeSize(const OIIO::ImageSpec& spec) {
    std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
    if (spec.depth > 1) size += "x" + std::to_string(spec.depth);
    return size;
}

std::string describeChannels(const OIIO::ImageSpec& spec) {
    std::string names;
    for (int c = 0; c < spec.nchannels; ++c) {
        if (c > 0) names += ",";
        names += spec.channel_name(c);
    }
    return std::to_string(spec.nchannels) + (spec.nchannels == 1 ? " channel (" : " channels (") + names + ")";
}

}  // namespace

OIIO::ImageBuf readImageForComparison(const std::filesystem::path& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) throw InputError(path.string(), "", "no such file");
    if (std::filesystem::is_directory(path, error)) throw InputError(path.string(), "", "is a directory, not an image");
    // Keep PNG's straight alpha as stored, so that every channel is compared as written.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::ImageBuf image(path.string(), 0, 0, nullptr, &config);
    if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        std::string why = image.geterror();
        throw InputError(path.string(), "", "cannot read the image" + (why.empty() ? std::string() : ": " + why));
    }
    if (image.deep()) throw InputError(path.string(), "", "deep images cannot be compared");
    return image;
}

void requireComparable(const OIIO::ImageBuf& actual, const std::string& actualName,
                       const OIIO::ImageBuf& expected, const std::string& expectedName) {
    const OIIO::ImageSpec& a = actual.spec();
    const OIIO::ImageSpec& e = expected.spec();
    if (a.width != e.width || a.height != e.height || a.depth != e.depth) {
        throw InputError("", "", "the images differ in size: " + actualName + " is " + describeSize(a) + ", " +
                                     expectedName + " is " + describeSize(e));
    }
    if (a.x != e.x || a.y != e.y || a.z != e.z) {
        // (OpenImageIO would compare the union of the two data windows, padding with zeros.)
        throw InputError("", "", "the images differ in data window origin: " + actualName + " starts at (" +
                                     std::to_string(a.x) + ", " + std::to_string(a.y) + "), " + expectedName +
                                     " at (" + std::to_string(e.x) + ", " + std::to_string(e.y) + ")");
    }
    if (a.nchannels != e.nchannels) {
        throw InputError("", "", "the images differ in channel count: " + actualName + " has " +
                                     describeChannels(a) + ", " + expectedName + " has " + describeChannels(e));
    }
}

double ImageComparison::percentOverFail() const {
    return counts.pixels == 0 ? 0.0 : 100.0 * static_cast<double>(counts.pixelsOverFail) / static_cast<double>(counts.pixels);
}

double ImageComparison::percentOverWarn() const {
    return counts.pixels == 0 ? 0.0 : 100.0 * static_cast<double>(counts.pixelsOverWarn) / static_cast<double>(counts.pixels);
}

ImageComparison compareImages(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                              const Thresholds& thresholds) {
    const OIIO::ImageSpec& spec = expected.spec();
    // OpenImageIO takes float thresholds; the conversion of idiff's defaults is exact enough
    // (1e-6 is far below an 8-bit step of 1/255) and infinity stays infinity.
    OIIO::ImageBufAlgo::CompareResults results = OIIO::ImageBufAlgo::compare(
        actual, expected, static_cast<float>(thresholds.fail), static_cast<float>(thresholds.warn));
    // (results.error is not an error report: OpenImageIO 2.4 sets it whenever any pixel is
    // over failthresh. Sizes and channels were checked by requireComparable.)

    ImageComparison comparison;
    comparison.width = spec.width;
    comparison.height = spec.height;
    for (int c = 0; c < spec.nchannels; ++c) comparison.channelNames.push_back(spec.channel_name(c));
    comparison.thresholds = thresholds;
    comparison.counts.pixels = static_cast<std::uint64_t>(spec.image_pixels());
    comparison.counts.pixelsOverFail = results.nfail;
    comparison.counts.pixelsOverWarn = results.nwarn;
    comparison.counts.maxError = results.maxerror;
    comparison.ssim = meanSSIM(actual, expected);
    comparison.counts.ssim = comparison.ssim;
    if (thresholds.minSSIM && !comparison.ssim) {
        throw InputError("", "--minssim", "SSIM needs images of at least 11x11 pixels, these are " +
                                              std::to_string(spec.width) + "x" + std::to_string(spec.height));
    }
    comparison.verdict = decideVerdict(comparison.counts, thresholds);
    if (results.maxerror > 0.0) {
        comparison.maxX = results.maxx;
        comparison.maxY = results.maxy;
        comparison.maxChannel = results.maxc;
    }
    comparison.meanError = results.meanerror;
    comparison.rmse = results.rms_error;
    comparison.psnr = results.rms_error > 0.0 ? 20.0 * std::log10(1.0 / results.rms_error) : kInfinity;
    return comparison;
}

ImageComparison compareImageFiles(const std::filesystem::path& actual, const std::filesystem::path& expected,
                                  const Thresholds& thresholds) {
    OIIO::ImageBuf actualImage = readImageForComparison(actual);
    OIIO::ImageBuf expectedImage = readImageForComparison(expected);
    requireComparable(actualImage, actual.string(), expectedImage, expected.string());
    return compareImages(actualImage, expectedImage, thresholds);
}

}  // namespace rasterpipe::compare
