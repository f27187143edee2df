#include <rasterpipe/compare/summary.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace rasterpipe::compare {

namespace {

std::string upper(std::string text) {
    for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return text;
}

std::string pixelsWord(std::uint64_t n) { return n == 1 ? "pixel" : "pixels"; }

nlohmann::json numberOrNull(double value) {
    if (!std::isfinite(value)) return nullptr;
    return value;
}

}  // namespace

std::string formatNumber(double value, int significantDigits) {
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (std::isnan(value)) return "nan";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, value);
    return buffer;
}

std::string formatSummary(const ImageComparison& c, const std::string& actualName, const std::string& expectedName) {
    const Thresholds& t = c.thresholds;
    std::string line = upper(verdictName(c.verdict)) + ": " + actualName + " vs " + expectedName + ": ";
    line += std::to_string(c.counts.pixelsOverFail) + " of " + std::to_string(c.counts.pixels) + " " +
            pixelsWord(c.counts.pixels) + " (" + formatNumber(c.percentOverFail()) + "%) over fail " +
            formatNumber(t.fail) + " (" + formatNumber(t.failPercent) + "% allowed), " +
            std::to_string(c.counts.pixelsOverWarn) + " over warn " + formatNumber(t.warn) + " (" +
            formatNumber(t.warnPercent) + "% allowed); ";
    if (c.maxX && c.maxY && c.maxChannel) {
        line += "worst " + formatNumber(c.counts.maxError) + " at (" + std::to_string(*c.maxX) + ", " +
                std::to_string(*c.maxY) + ") channel " + c.channelNames.at(static_cast<std::size_t>(*c.maxChannel));
        if (c.counts.maxError > t.hardFail) line += " > hardfail " + formatNumber(t.hardFail);
        else if (c.counts.maxError > t.hardWarn) line += " > hardwarn " + formatNumber(t.hardWarn);
    } else {
        line += "identical";
    }
    line += "; mean error " + formatNumber(c.meanError) + "; RMSE " + formatNumber(c.rmse) + "; PSNR " +
            (std::isinf(c.psnr) ? std::string("inf") : formatNumber(c.psnr, 4)) + " dB; SSIM " +
            (c.ssim ? formatNumber(*c.ssim, 5) : std::string("n/a (smaller than 11x11)"));
    if (t.minSSIM && c.ssim && *c.ssim < *t.minSSIM) line += " < minssim " + formatNumber(*t.minSSIM, 5);
    return line;
}

std::string formatJson(const ImageComparison& c, const std::string& actualName, const std::string& expectedName) {
    nlohmann::json j;
    j["verdict"] = verdictName(c.verdict);
    j["actual"] = actualName;
    j["expected"] = expectedName;
    j["width"] = c.width;
    j["height"] = c.height;
    j["channels"] = c.channelNames;
    j["thresholds"] = {{"fail", numberOrNull(c.thresholds.fail)},
                       {"failpercent", c.thresholds.failPercent},
                       {"hardfail", numberOrNull(c.thresholds.hardFail)},
                       {"warn", numberOrNull(c.thresholds.warn)},
                       {"warnpercent", c.thresholds.warnPercent},
                       {"hardwarn", numberOrNull(c.thresholds.hardWarn)},
                       {"minssim", c.thresholds.minSSIM ? nlohmann::json(*c.thresholds.minSSIM) : nlohmann::json(nullptr)}};
    j["pixels"] = c.counts.pixels;
    j["pixels_over_fail"] = c.counts.pixelsOverFail;
    j["percent_over_fail"] = c.percentOverFail();
    j["pixels_over_warn"] = c.counts.pixelsOverWarn;
    j["percent_over_warn"] = c.percentOverWarn();
    j["max_error"] = c.counts.maxError;
    if (c.maxX && c.maxY && c.maxChannel) {
        j["max_error_at"] = {{"x", *c.maxX},
                             {"y", *c.maxY},
                             {"channel", c.channelNames.at(static_cast<std::size_t>(*c.maxChannel))}};
    } else {
        j["max_error_at"] = nullptr;
    }
    j["mean_error"] = c.meanError;
    j["rmse"] = c.rmse;
    j["psnr"] = numberOrNull(c.psnr);
    j["ssim"] = c.ssim ? nlohmann::json(*c.ssim) : nlohmann::json(nullptr);
    return j.dump();
}

std::string formatTroubleJson(const std::string& message, const std::string& actualName,
                              const std::string& expectedName) {
    nlohmann::json j;
    j["verdict"] = "trouble";
    j["actual"] = actualName;
    j["expected"] = expectedName;
    j["message"] = message;
    return j.dump();
}

}  // namespace rasterpipe::compare
