#include <rasterpipe/compare/folder_comparison.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <set>
#include <string_view>
#include <system_error>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::compare {

namespace {

namespace fs = std::filesystem;

// The formats golden images come in; anything else in the folders (logs, JSON) is ignored.
constexpr std::array<std::string_view, 11> kImageExtensions = {
    ".png", ".exr", ".tif", ".tiff", ".jpg", ".jpeg", ".hdr", ".bmp", ".tga", ".ppm", ".webp"};

void requireDirectory(const fs::path& dir) {
    std::error_code error;
    if (!fs::exists(dir, error)) throw InputError(dir.string(), "", "no such directory");
    if (!fs::is_directory(dir, error)) throw InputError(dir.string(), "", "is not a directory");
}

bool hidden(const fs::path& relative) {
    for (const fs::path& part : relative) {
        std::string name = part.string();
        if (!name.empty() && name[0] == '.') return true;
    }
    return false;
}

std::set<fs::path> imagesUnder(const fs::path& dir) {
    std::set<fs::path> images;
    std::error_code error;
    fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, error);
    if (error) throw InputError(dir.string(), "", "cannot list the directory: " + error.message());
    for (const fs::directory_entry& entry : it) {
        if (!entry.is_regular_file(error)) continue;
        fs::path relative = fs::relative(entry.path(), dir, error);
        if (error || hidden(relative) || !looksLikeImage(relative)) continue;
        images.insert(relative);
    }
    return images;
}

}  // namespace

std::string entryStatusName(EntryStatus status) {
    switch (status) {
        case EntryStatus::Pass: return "pass";
        case EntryStatus::Warn: return "warn";
        case EntryStatus::Fail: return "fail";
        case EntryStatus::Missing: return "missing";
        case EntryStatus::NoReference: return "no-reference";
        case EntryStatus::Trouble: return "trouble";
    }
    return "trouble";
}

double FolderEntry::sortError() const { return comparison ? comparison->counts.maxError : kInfinity; }

std::size_t FolderComparison::count(EntryStatus status) const {
    return static_cast<std::size_t>(
        std::count_if(entries.begin(), entries.end(), [&](const FolderEntry& e) { return e.status == status; }));
}

std::size_t FolderComparison::failures() const {
    return static_cast<std::size_t>(
        std::count_if(entries.begin(), entries.end(), [](const FolderEntry& e) { return e.failed(); }));
}

bool looksLikeImage(const fs::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return std::find(kImageExtensions.begin(), kImageExtensions.end(), extension) != kImageExtensions.end();
}

FolderComparison compareFolders(const fs::path& actualDir, const fs::path& expectedDir, const Thresholds& thresholds) {
    requireDirectory(actualDir);
    requireDirectory(expectedDir);
    FolderComparison result{actualDir, expectedDir, thresholds, {}};
    std::set<fs::path> actual = imagesUnder(actualDir);
    std::set<fs::path> expected = imagesUnder(expectedDir);
    std::set<fs::path> all = actual;
    all.insert(expected.begin(), expected.end());

    for (const fs::path& relative : all) {
        FolderEntry entry;
        entry.relativePath = relative;
        bool haveActual = actual.count(relative) > 0;
        bool haveExpected = expected.count(relative) > 0;
        if (!haveActual) {
            entry.status = EntryStatus::Missing;
            entry.message = "expected " + (expectedDir / relative).string() + " but " + actualDir.string() +
                            " has no such image";
        } else if (!haveExpected) {
            entry.status = EntryStatus::NoReference;
            entry.message = "no reference: " + expectedDir.string() + " has no " + relative.string();
        } else {
            try {
                entry.comparison = compareImageFiles(actualDir / relative, expectedDir / relative, thresholds);
                switch (entry.comparison->verdict) {
                    case Verdict::Pass: entry.status = EntryStatus::Pass; break;
                    case Verdict::Warn: entry.status = EntryStatus::Warn; break;
                    case Verdict::Fail: entry.status = EntryStatus::Fail; break;
                }
            } catch (const InputError& error) {
                entry.status = EntryStatus::Trouble;
                entry.message = error.what();
            }
        }
        result.entries.push_back(std::move(entry));
    }
    return result;
}

}  // namespace rasterpipe::compare
