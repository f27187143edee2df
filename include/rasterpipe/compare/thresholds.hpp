// The thresholds of a comparison and the verdict they give, with idiff's meaning and idiff's
// defaults (OpenImageIO's `idiff --help`, 2.4): a pixel "fails" when any of its channels
// differs by more than `fail`, "warns" when any differs by more than `warn`. The comparison
// fails when more than `failPercent` % of the pixels fail, or when any channel of any pixel
// differs by more than `hardFail`; otherwise it warns under the same rules with `warn`,
// `warnPercent` and `hardWarn`; otherwise it passes. Values are compared as floats in 0..1
// (an 8-bit value v is v/255), see docs/compare.md. One addition to idiff: `minSSIM`, when
// set, also fails a comparison whose mean SSIM (ssim.hpp) is below it.
//
// Not here: computing the statistics (image_comparison.hpp) or printing them (summary.hpp).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace rasterpipe::compare {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Thresholds {
    double fail = 1e-6;         // idiff -fail: per-channel absolute difference
    double failPercent = 0.0;   // idiff -failpercent: share of pixels (%) allowed over `fail`
    double hardFail = kInfinity;  // idiff -hardfail: no channel of any pixel may exceed it
    double warn = 1e-6;         // idiff -warn
    double warnPercent = 0.0;   // idiff -warnpercent
    double hardWarn = kInfinity;  // idiff -hardwarn
    std::optional<double> minSSIM;  // not idiff's: fail when mean SSIM < minSSIM (unset: unchecked)
};

enum class Verdict { Pass, Warn, Fail };

// "pass", "warn", "fail".
std::string verdictName(Verdict verdict);

// The counts a verdict is decided from.
struct ThresholdCounts {
    std::uint64_t pixels = 0;          // pixels compared (width x height)
    std::uint64_t pixelsOverFail = 0;  // pixels with any channel over `fail`
    std::uint64_t pixelsOverWarn = 0;  // pixels with any channel over `warn`
    double maxError = 0.0;             // largest per-channel absolute difference
    std::optional<double> ssim;        // mean SSIM, when computed
};

// idiff's rule (src/idiff/idiff.cpp): fail if pixelsOverFail > failPercent% of the pixels or
// maxError > hardFail (or, if minSSIM is set, ssim < minSSIM); else warn by the same rule
// with the warn thresholds; else pass.
Verdict decideVerdict(const ThresholdCounts& counts, const Thresholds& thresholds);

// Throws InputError naming `option` when a threshold is negative or NaN, a percentage lies
// outside 0..100, or minSSIM outside -1..1.
void validateThresholds(const Thresholds& thresholds);

}  // namespace rasterpipe::compare
