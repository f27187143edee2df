// `rasterpipe compare`: golden-image comparison of two images, or of two folders of images,
// with idiff's thresholds (docs/compare.md). Exit codes follow diff(1) and cmp(1): 0 the
// images pass (or only warn), 1 they fail, 2 trouble (bad option, unreadable file, different
// sizes or channel counts).
#include <cctype>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <rasterpipe/compare/difference_picture.hpp>
#include <rasterpipe/compare/folder_comparison.hpp>
#include <rasterpipe/compare/html_report.hpp>
#include <rasterpipe/compare/image_comparison.hpp>
#include <rasterpipe/compare/image_output.hpp>
#include <rasterpipe/compare/side_by_side.hpp>
#include <rasterpipe/compare/summary.hpp>
#include <rasterpipe/io/input_error.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace rasterpipe::cli {

namespace {

namespace fs = std::filesystem;
using compare::EntryStatus;
using compare::Thresholds;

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

struct CompareOptions {
    std::vector<std::string> positional;
    Thresholds thresholds;
    bool json = false;
    bool folders = false;
    std::optional<fs::path> diff, sideBySide, report;
};

// Like ArgumentCursor::parseDouble, but "inf" is a legal value (the default of --hardfail).
double parseThreshold(const std::string& option, const std::string& text) {
    if (text == "inf" || text == "infinity") return compare::kInfinity;
    return ArgumentCursor::parseDouble(option, text);
}

CompareOptions parseOptions(const Arguments& args) {
    CompareOptions options;
    ArgumentCursor cursor(args);
    while (!cursor.done()) {
        std::string word = cursor.next();
        // idiff spells its options with one dash; accept that spelling too.
        if (word.size() > 2 && word[0] == '-' && word[1] != '-') word = "-" + word;
        if (word == "--fail") options.thresholds.fail = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--failpercent") options.thresholds.failPercent = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--hardfail") options.thresholds.hardFail = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--warn") options.thresholds.warn = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--warnpercent") options.thresholds.warnPercent = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--hardwarn") options.thresholds.hardWarn = parseThreshold(word, cursor.valueFor(word));
        else if (word == "--minssim") options.thresholds.minSSIM = ArgumentCursor::parseDouble(word, cursor.valueFor(word));
        else if (word == "--json") options.json = true;
        else if (word == "--dir") options.folders = true;
        else if (word == "--diff") options.diff = cursor.valueFor(word);
        else if (word == "--side-by-side") options.sideBySide = cursor.valueFor(word);
        else if (word == "--report") options.report = cursor.valueFor(word);
        else if (word.size() > 1 && word[0] == '-') throw InputError("", word, "unknown option (see rasterpipe compare --help)");
        else options.positional.push_back(word);
    }
    compare::validateThresholds(options.thresholds);
    const char* what = options.folders ? "ACTUAL_DIR and EXPECTED_DIR" : "ACTUAL and EXPECTED";
    if (options.positional.size() != 2) {
        throw InputError("", "", std::string("expected two arguments, ") + what + ", got " +
                                     std::to_string(options.positional.size()) + " (see rasterpipe compare --help)");
    }
    if (options.folders && (options.diff || options.sideBySide)) {
        throw InputError("", options.diff ? "--diff" : "--side-by-side",
                         "applies to two images; with --dir the report shows every difference");
    }
    if (!options.folders && options.report) throw InputError("", "--report", "needs --dir");
    return options;
}

int compareTwoImages(const CompareOptions& options) {
    const std::string& actualName = options.positional[0];
    const std::string& expectedName = options.positional[1];
    try {
        OIIO::ImageBuf actual = compare::readImageForComparison(actualName);
        OIIO::ImageBuf expected = compare::readImageForComparison(expectedName);
        compare::requireComparable(actual, actualName, expected, expectedName);
        compare::ImageComparison result = compare::compareImages(actual, expected, options.thresholds);
        if (options.diff || options.sideBySide) {
            OIIO::ImageBuf difference = compare::makeDifferencePicture(actual, expected, options.thresholds);
            if (options.diff) compare::writePngAtomically(*options.diff, difference);
            if (options.sideBySide) {
                compare::writePngAtomically(*options.sideBySide, compare::makeSideBySide(expected, actual, difference));
            }
        }
        std::cout << (options.json ? compare::formatJson(result, actualName, expectedName)
                                   : compare::formatSummary(result, actualName, expectedName))
                  << "\n";
        return result.verdict == compare::Verdict::Fail ? kExitFailure : kExitSuccess;
    } catch (const InputError& error) {
        // Machines reading --json get the trouble too; main() still reports it and exits 2.
        if (options.json) std::cout << compare::formatTroubleJson(error.what(), actualName, expectedName) << "\n";
        throw;
    }
}

int compareTwoFolders(const CompareOptions& options) {
    const fs::path actualDir = options.positional[0];
    const fs::path expectedDir = options.positional[1];
    compare::FolderComparison result = compare::compareFolders(actualDir, expectedDir, options.thresholds);
    if (options.report) compare::writeHtmlReport(*options.report, result);

    if (options.json) {
        nlohmann::json j;
        j["actual_dir"] = actualDir.string();
        j["expected_dir"] = expectedDir.string();
        j["failures"] = result.failures();
        j["entries"] = nlohmann::json::array();
        for (const compare::FolderEntry& entry : result.entries) {
            nlohmann::json e;
            e["path"] = entry.relativePath.string();
            e["status"] = compare::entryStatusName(entry.status);
            if (entry.comparison) {
                e["comparison"] = nlohmann::json::parse(compare::formatJson(
                    *entry.comparison, (actualDir / entry.relativePath).string(), (expectedDir / entry.relativePath).string()));
            } else {
                e["message"] = entry.message;
            }
            j["entries"].push_back(e);
        }
        if (options.report) j["report"] = options.report->string();
        std::cout << j.dump() << "\n";
    } else {
        for (const compare::FolderEntry& entry : result.entries) {
            if (entry.comparison) {
                std::cout << compare::formatSummary(*entry.comparison, (actualDir / entry.relativePath).string(),
                                                    (expectedDir / entry.relativePath).string())
                          << "\n";
            } else {
                std::string status = compare::entryStatusName(entry.status);
                for (char& c : status) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
                std::cout << status << ": " << entry.relativePath.string() << ": " << entry.message << "\n";
            }
        }
        std::cout << result.entries.size() << " images: " << result.failures() << " failing ("
                  << result.count(EntryStatus::Fail) << " fail, " << result.count(EntryStatus::Missing) << " missing, "
                  << result.count(EntryStatus::NoReference) << " without a reference, "
                  << result.count(EntryStatus::Trouble) << " trouble), " << result.count(EntryStatus::Warn) << " warn, "
                  << result.count(EntryStatus::Pass) << " pass";
        if (options.report) std::cout << "; report " << options.report->string();
        std::cout << "\n";
    }
    if (result.anyTrouble()) return kExitBadInput;
    return result.failures() > 0 ? kExitFailure : kExitSuccess;
}

}  // namespace

int runCompare(const Arguments& args) {
    for (const std::string& word : args) {
        if (word == "--help" || word == "-h") {
            std::cout << kCompareUsage;
            return kExitSuccess;
        }
    }
    CompareOptions options = parseOptions(args);
    return options.folders ? compareTwoFolders(options) : compareTwoImages(options);
}

}  // namespace rasterpipe::cli
