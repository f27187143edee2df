// `rasterpipe compare`: golden-image comparison of two images, or of two folders of images,
// with idiff's thresholds (docs/compare.md). Exit codes follow diff(1) and cmp(1): 0 the
// images pass (or only warn), 1 they fail, 2 trouble (bad option, unreadable file, different
// sizes or channel counts).
//
// The command line is parsed here, in the executable; the comparison runs in the
// OpenImageIO module (oiio/oiio_module.hpp), loaded only now, so that commands which do not
// read images through OpenImageIO do not pay for loading it.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/compare/compare_request.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "threshold_arguments.hpp"

namespace rasterpipe::cli {

namespace {

using compare::CompareOutcome;
using compare::CompareRequest;

constexpr const char* kCompareFooter = R"(Compares images channel by channel as floats in 0..1 (8-bit v is v/255), with idiff's rules.
A pixel is over a threshold when any of its channels differs by more than it. With --dir,
ACTUAL and EXPECTED are folders whose images of the same name are compared. idiff's
one-dash spellings (-fail 0.004) are accepted too.

Examples:
  rasterpipe compare actual.png expected.png --fail 0.004 --failpercent 0.1 --diff diff.png
  rasterpipe compare --dir out/ golden/ --report report.html

Exit codes: 0 pass or warn, 1 fail, 2 trouble (unreadable file, different sizes or channels),
4 the OpenImageIO module is missing)";

struct CompareWords {
    CompareRequest request;
    std::optional<std::string> actual, expected;
};

CompareRequest finishRequest(const CLI::App& command, CompareWords& words) {
    CompareRequest& request = words.request;
    std::size_t given = (words.actual ? 1 : 0) + (words.expected ? 1 : 0);
    for (const std::string& word : command.remaining()) {
        if (word.size() > 1 && word[0] == '-') throw InputError("", word, "unknown option (see rasterpipe compare --help)");
        ++given;
    }
    compare::validateThresholds(request.thresholds);
    const char* what = request.folders ? "ACTUAL_DIR and EXPECTED_DIR" : "ACTUAL and EXPECTED";
    if (given != 2) {
        throw InputError("", "", std::string("expected two arguments, ") + what + ", got " + std::to_string(given) +
                                     " (see rasterpipe compare --help)");
    }
    request.actual = *words.actual;
    request.expected = *words.expected;
    if (request.folders && (request.diff || request.sideBySide)) {
        throw InputError("", request.diff ? "--diff" : "--side-by-side",
                         "applies to two images; with --dir the report shows every difference");
    }
    if (!request.folders && request.report) throw InputError("", "--report", "needs --dir");
    return request;
}

}  // namespace

CommandRunner defineCompareCommand(CLI::App& command) {
    auto w = std::make_shared<CompareWords>();
    CompareRequest& r = w->request;
    command.footer(kCompareFooter);
    addValueOption(command, "ACTUAL", "", "the image (or with --dir the folder) under test", w->actual);
    addValueOption(command, "EXPECTED", "", "the reference image (or folder)", w->expected);
    addThresholdOptions(command, r.thresholds, "", "Thresholds (idiff's defaults)");
    addFlag(command, "--dir", "compare two folders: ACTUAL_DIR EXPECTED_DIR", r.folders);
    addFlag(command, "--json", "print a JSON object instead of the summary line", r.json)->group("Output");
    addValueOption(command, "--diff", "D.png", "write a difference picture (heat map over the dimmed expected image)",
                   [&r](const std::string&, const std::string& text) { r.diff = text; })
        ->group("Output");
    addValueOption(command, "--side-by-side", "S.png", "write expected | actual | difference",
                   [&r](const std::string&, const std::string& text) { r.sideBySide = text; })
        ->group("Output");
    addValueOption(command, "--report", "R.html", "with --dir: write a self-contained HTML report",
                   [&r](const std::string&, const std::string& text) { r.report = text; })
        ->group("Output");
    return [&command, w] {
        CompareRequest request = finishRequest(command, *w);
        switch (oiioModule("to compare images").runComparison(request)) {
            case CompareOutcome::Pass: return kExitSuccess;
            case CompareOutcome::Fail: return kExitFailure;
            case CompareOutcome::Trouble: return kExitBadInput;
        }
        return kExitInternalError;
    };
}

// idiff spells its options with one dash ("-fail 0.004"): main() passes compare's words
// through this before parsing.
std::vector<std::string> withIdiffSpellings(std::vector<std::string> words) {
    for (std::string& word : words)
        if (word.size() > 2 && word[0] == '-' && word[1] != '-' && !(word[1] >= '0' && word[1] <= '9')) word = "-" + word;
    return words;
}

}  // namespace rasterpipe::cli
