// runComparison: the body of `rasterpipe compare` after its command line is parsed
// (compare/compare_request.hpp). It runs inside the OpenImageIO module; its output is the
// command's (docs/compare.md): one summary line per image pair, or JSON.
#include <rasterpipe/compare/compare_request.hpp>

#include <cctype>
#include <iostream>

#include <nlohmann/json.hpp>

#include <rasterpipe/compare/difference_picture.hpp>
#include <rasterpipe/compare/folder_comparison.hpp>
#include <rasterpipe/compare/html_report.hpp>
#include <rasterpipe/compare/image_comparison.hpp>
#include <rasterpipe/compare/image_output.hpp>
#include <rasterpipe/compare/side_by_side.hpp>
#include <rasterpipe/compare/summary.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::compare {

namespace {

namespace fs = std::filesystem;

CompareOutcome compareTwoImages(const CompareRequest& request) {
    const std::string& actualName = request.actual;
    const std::string& expectedName = request.expected;
    try {
        OIIO::ImageBuf actual = readImageForComparison(actualName);
        OIIO::ImageBuf expected = readImageForComparison(expectedName);
        requireComparable(actual, actualName, expected, expectedName);
        ImageComparison result = compareImages(actual, expected, request.thresholds);
        if (request.diff || request.sideBySide) {
            OIIO::ImageBuf difference = makeDifferencePicture(actual, expected, request.thresholds);
            if (request.diff) writePngAtomically(*request.diff, difference);
            if (request.sideBySide) writePngAtomically(*request.sideBySide, makeSideBySide(expected, actual, difference));
        }
        std::cout << (request.json ? formatJson(result, actualName, expectedName)
                                   : formatSummary(result, actualName, expectedName))
                  << "\n";
        return result.verdict == Verdict::Fail ? CompareOutcome::Fail : CompareOutcome::Pass;
    } catch (const InputError& error) {
        // Machines reading --json get the trouble too; main() still reports it and exits 2.
        if (request.json) std::cout << formatTroubleJson(error.what(), actualName, expectedName) << "\n";
        throw;
    }
}

CompareOutcome compareTwoFolders(const CompareRequest& request) {
    const fs::path actualDir = request.actual;
    const fs::path expectedDir = request.expected;
    FolderComparison result = compareFolders(actualDir, expectedDir, request.thresholds);
    if (request.report) writeHtmlReport(*request.report, result);

    if (request.json) {
        nlohmann::json j;
        j["actual_dir"] = actualDir.string();
        j["expected_dir"] = expectedDir.string();
        j["failures"] = result.failures();
        j["entries"] = nlohmann::json::array();
        for (const FolderEntry& entry : result.entries) {
            nlohmann::json e;
            e["path"] = entry.relativePath.string();
            e["status"] = entryStatusName(entry.status);
            if (entry.comparison) {
                e["comparison"] = nlohmann::json::parse(formatJson(
                    *entry.comparison, (actualDir / entry.relativePath).string(), (expectedDir / entry.relativePath).string()));
            } else {
                e["message"] = entry.message;
            }
            j["entries"].push_back(e);
        }
        if (request.report) j["report"] = request.report->string();
        std::cout << j.dump() << "\n";
    } else {
        for (const FolderEntry& entry : result.entries) {
            if (entry.comparison) {
                std::cout << formatSummary(*entry.comparison, (actualDir / entry.relativePath).string(),
                                           (expectedDir / entry.relativePath).string())
                          << "\n";
            } else {
                std::string status = entryStatusName(entry.status);
                for (char& c : status) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
                std::cout << status << ": " << entry.relativePath.string() << ": " << entry.message << "\n";
            }
        }
        std::cout << result.entries.size() << " images: " << result.failures() << " failing ("
                  << result.count(EntryStatus::Fail) << " fail, " << result.count(EntryStatus::Missing) << " missing, "
                  << result.count(EntryStatus::NoReference) << " without a reference, "
                  << result.count(EntryStatus::Trouble) << " trouble), " << result.count(EntryStatus::Warn) << " warn, "
                  << result.count(EntryStatus::Pass) << " pass";
        if (request.report) std::cout << "; report " << request.report->string();
        std::cout << "\n";
    }
    if (result.anyTrouble()) return CompareOutcome::Trouble;
    return result.failures() > 0 ? CompareOutcome::Fail : CompareOutcome::Pass;
}

}  // namespace

CompareOutcome runComparison(const CompareRequest& request) {
    return request.folders ? compareTwoFolders(request) : compareTwoImages(request);
}

}  // namespace rasterpipe::compare
