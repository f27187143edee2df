// What `rasterpipe compare` was asked to do, once its command line is parsed, and the
// outcome that becomes its exit code. The split exists for start-up time: the command line
// is parsed by the executable, which does not link OpenImageIO; the comparison itself runs
// in the OpenImageIO module (oiio/oiio_module.hpp), which calls runComparison.
//
// Not here: parsing (src/cli/command_compare.cpp), the comparison (image_comparison.hpp,
// folder_comparison.hpp), printing (summary.hpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <rasterpipe/compare/thresholds.hpp>

namespace rasterpipe::compare {

struct CompareRequest {
    std::string actual, expected;  // two images, or two folders when `folders`
    bool folders = false;
    Thresholds thresholds;
    bool json = false;  // a JSON object on standard output instead of the summary lines
    std::optional<std::filesystem::path> diff, sideBySide;  // two images only
    std::optional<std::filesystem::path> report;            // two folders only
};

// Pass also covers Warn; the CLI maps these to exit codes 0, 1 and 2 (README, "Exit codes").
enum class CompareOutcome { Pass, Fail, Trouble };

// Compares (the thresholds already checked by validateThresholds), writes the requested
// pictures or report, and prints the summary (or JSON) on standard output. Throws InputError for trouble with two images (after
// printing it as JSON when `json`); trouble in a folder is an entry's status and the outcome.
CompareOutcome runComparison(const CompareRequest& request);

}  // namespace rasterpipe::compare
