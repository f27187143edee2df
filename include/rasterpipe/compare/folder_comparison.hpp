// `rasterpipe compare --dir ACTUAL_DIR EXPECTED_DIR`: every image in either folder (searched
// recursively, by relative path; names starting with '.' are skipped, as are files that are
// not images by extension) is matched with its namesake in the other folder.
//
// Every one of these counts as a failure of the folder comparison:
//   fail           both present, and the comparison fails its thresholds;
//   missing        in EXPECTED_DIR only: the image that should have been produced was not;
//   no-reference   in ACTUAL_DIR only: a new image nobody has approved a reference for;
//   trouble        both present, but unreadable, or of different sizes or channel counts.
// pass and warn are not failures.
//
// Not here: the HTML page (html_report.hpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/compare/image_comparison.hpp>

namespace rasterpipe::compare {

enum class EntryStatus { Pass, Warn, Fail, Missing, NoReference, Trouble };

// "pass", "warn", "fail", "missing", "no-reference", "trouble".
std::string entryStatusName(EntryStatus status);

struct FolderEntry {
    std::filesystem::path relativePath;  // the same in both folders
    EntryStatus status = EntryStatus::Trouble;
    std::optional<ImageComparison> comparison;  // when both were compared
    std::string message;                         // for missing, no-reference and trouble

    bool failed() const { return status != EntryStatus::Pass && status != EntryStatus::Warn; }
    // The sort key of the report's "error" column: the worst channel difference, and
    // +infinity for an entry that could not be compared at all (they sort first).
    double sortError() const;
};

struct FolderComparison {
    std::filesystem::path actualDir;
    std::filesystem::path expectedDir;
    Thresholds thresholds;
    std::vector<FolderEntry> entries;  // sorted by relative path

    std::size_t count(EntryStatus status) const;
    std::size_t failures() const;
    bool anyTrouble() const { return count(EntryStatus::Trouble) > 0; }
};

// File extensions (lower case, with the dot) that are taken for images.
bool looksLikeImage(const std::filesystem::path& path);

// Throws InputError when either folder does not exist or is not a directory.
FolderComparison compareFolders(const std::filesystem::path& actualDir, const std::filesystem::path& expectedDir,
                                const Thresholds& thresholds);

}  // namespace rasterpipe::compare
