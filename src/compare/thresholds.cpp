#include <rasterpipe/compare/thresholds.hpp>

#include <cmath>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::compare {

std::string verdictName(Verdict verdict) {
    switch (verdict) {
        case Verdict::Pass: return "pass";
        case Verdict::Warn: return "warn";
        case Verdict::Fail: return "fail";
    }
    return "fail";
}

Verdict decideVerdict(const ThresholdCounts& counts, const Thresholds& thresholds) {
    // The allowance is a share of the pixel count, compared as idiff does: strictly more
    // pixels than allowed fail (so failPercent 0 allows none).
    double pixels = static_cast<double>(counts.pixels);
    double allowedFailures = thresholds.failPercent / 100.0 * pixels;
    double allowedWarnings = thresholds.warnPercent / 100.0 * pixels;
    if (static_cast<double>(counts.pixelsOverFail) > allowedFailures || counts.maxError > thresholds.hardFail) {
        return Verdict::Fail;
    }
    if (thresholds.minSSIM && counts.ssim && *counts.ssim < *thresholds.minSSIM) return Verdict::Fail;
    if (static_cast<double>(counts.pixelsOverWarn) > allowedWarnings || counts.maxError > thresholds.hardWarn) {
        return Verdict::Warn;
    }
    return Verdict::Pass;
}

namespace {

void requireNonNegative(const char* option, double value) {
    if (std::isnan(value) || value < 0.0) {
        throw InputError("", option, "expected a non-negative number, got " + std::to_string(value));
    }
}

void requirePercentage(const char* option, double value) {
    if (std::isnan(value) || value < 0.0 || value > 100.0) {
        throw InputError("", option, "expected a percentage between 0 and 100, got " + std::to_string(value));
    }
}

}  // namespace

void validateThresholds(const Thresholds& thresholds) {
    requireNonNegative("--fail", thresholds.fail);
    requirePercentage("--failpercent", thresholds.failPercent);
    requireNonNegative("--hardfail", thresholds.hardFail);
    requireNonNegative("--warn", thresholds.warn);
    requirePercentage("--warnpercent", thresholds.warnPercent);
    requireNonNegative("--hardwarn", thresholds.hardWarn);
    if (thresholds.minSSIM && !(*thresholds.minSSIM >= -1.0 && *thresholds.minSSIM <= 1.0)) {
        throw InputError("", "--minssim", "expected a number between -1 and 1, got " + std::to_string(*thresholds.minSSIM));
    }
}

}  // namespace rasterpipe::compare
