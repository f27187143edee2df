// `rasterpipe compare`: golden-image comparison of two images, or of two folders of images,
// with idiff's thresholds (docs/compare.md). Exit codes follow diff(1) and cmp(1): 0 the
// images pass (or only warn), 1 they fail, 2 trouble (bad option, unreadable file, different
// sizes or channel counts).
//
// The command line is parsed here, in the executable; the comparison runs in the
// OpenImageIO module (oiio/oiio_module.hpp), loaded only now, so that commands which do not
// read images through OpenImageIO do not pay for loading it.
#include <iostream>
#include <string>
#include <vector>

#include <rasterpipe/compare/compare_request.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace rasterpipe::cli {

namespace {

using compare::CompareOutcome;
using compare::CompareRequest;

constexpr const char* kCompareUsage = R"(usage: rasterpipe compare ACTUAL EXPECTED [options]
       rasterpipe compare --dir ACTUAL_DIR EXPECTED_DIR [--report REPORT.html] [options]

Compares images channel by channel as floats in 0..1 (8-bit v is v/255), with idiff's rules.
A pixel is over a threshold when any of its channels differs by more than it.

thresholds (idiff's defaults):
  --fail X          per-channel difference a pixel fails at (1e-6)
  --failpercent P   percentage of pixels allowed to fail (0)
  --hardfail X      fail if any channel of any pixel differs by more (inf)
  --warn X          per-channel difference a pixel warns at (1e-6)
  --warnpercent P   percentage of pixels allowed to warn (0)
  --hardwarn X      warn if any channel of any pixel differs by more (inf)
  --minssim S       also fail when the mean SSIM is below S (not idiff's; unchecked by default)
output:
  --json            print a JSON object instead of the summary line
  --diff D.png      write a difference picture (heat map over the dimmed expected image)
  --side-by-side S.png  write expected | actual | difference
  --report R.html   with --dir: write a self-contained HTML report
exit codes: 0 pass or warn, 1 fail, 2 trouble (unreadable file, different sizes or channels)
)";

// Like ArgumentCursor::parseDouble, but "inf" is a legal value (the default of --hardfail).
double parseThreshold(const std::string& option, const std::string& text) {
    if (text == "inf" || text == "infinity") return compare::kInfinity;
    return ArgumentCursor::parseDouble(option, text);
}

CompareRequest parseRequest(const Arguments& args) {
    CompareRequest request;
    std::vector<std::string> positional;
    ArgumentCursor cursor(args);
    while (!cursor.done()) {
        std::string word = cursor.next();
        // idiff spells its options with one dash; accept that spelling too.
        if (word.size() > 2 && word[0] == '-' && word[1] != '-') word = "-" + word;
        if (word == "--fail") request.thresholds.fail = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--failpercent") request.thresholds.failPercent = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--hardfail") request.thresholds.hardFail = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--warn") request.thresholds.warn = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--warnpercent") request.thresholds.warnPercent = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--hardwarn") request.thresholds.hardWarn = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--minssim") request.thresholds.minSSIM = ArgumentCursor::parseDouble(word, cursor.valueFor(word));
        else if (word == "--json") request.json = true;
        else if (word == "--dir") request.folders = true;
        else if (word == "--diff") request.diff = cursor.valueFor(word);
        else if (word == "--side-by-side") request.sideBySide = cursor.valueFor(word);
        else if (word == "--report") request.report = cursor.valueFor(word);
        else if (word.size() > 1 && word[0] == '-') throw InputError("", word, "unknown option (see rasterpipe compare --help)");
        else positional.push_back(word);
    }
    compare::validateThresholds(request.thresholds);
    const char* what = request.folders ? "ACTUAL_DIR and EXPECTED_DIR" : "ACTUAL and EXPECTED";
    if (positional.size() != 2) {
        throw InputError("", "", std::string("expected two arguments, ") + what + ", got " +
                                     std::to_string(positional.size()) + " (see rasterpipe compare --help)");
    }
    request.actual = positional[0];
    request.expected = positional[1];
    if (request.folders && (request.diff || request.sideBySide)) {
        throw InputError("", request.diff ? "--diff" : "--side-by-side",
                         "applies to two images; with --dir the report shows every difference");
    }
    if (!request.folders && request.report) throw InputError("", "--report", "needs --dir");
    return request;
}

}  // namespace

int runCompare(const Arguments& args) {
    for (const std::string& word : args) {
        if (word == "--help" || word == "-h") {
            std::cout << kCompareUsage;
            return kExitSuccess;
        }
    }
    CompareRequest request = parseRequest(args);
    switch (oiioModule("to compare images").runComparison(request)) {
        case CompareOutcome::Pass: return kExitSuccess;
        case CompareOutcome::Fail: return kExitFailure;
        case CompareOutcome::Trouble: return kExitBadInput;
    }
    return kExitInternalError;
}

}  // namespace rasterpipe::cli
