// How a comparison is told: the one summary line people read and the JSON object machines
// read (`rasterpipe compare --json`). docs/compare.md documents both.
//
//   FAIL: out.png vs ref.png: 1 of 4096 pixels (0.0244%) over fail 1e-06 (0% allowed), 1 over
//   warn 1e-06; worst 0.502 at (17, 4) channel G; mean error 4.1e-05; RMSE 0.00392; PSNR 48.1 dB;
//   SSIM 0.99871
//
// (on one line). Not here: deciding the verdict (thresholds.hpp).
#pragma once

#include <string>

#include <rasterpipe/compare/image_comparison.hpp>

namespace rasterpipe::compare {

std::string formatSummary(const ImageComparison& comparison, const std::string& actualName,
                          const std::string& expectedName);

// A JSON object (one line): verdict, files, size, channels, thresholds, counts, worst pixel,
// mean error, RMSE, PSNR (null when infinite), SSIM (null when not computed).
std::string formatJson(const ImageComparison& comparison, const std::string& actualName,
                       const std::string& expectedName);

// The JSON object for a comparison that could not be made: {"verdict": "trouble", "message": ...}.
std::string formatTroubleJson(const std::string& message, const std::string& actualName,
                              const std::string& expectedName);

// A number as the summary prints it: %.3g-style, "inf" for infinity.
std::string formatNumber(double value, int significantDigits = 3);

}  // namespace rasterpipe::compare
