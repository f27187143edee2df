// Folder comparison: every kind of entry, and the HTML report's rows (the report is also
// loaded in a real browser by report_in_chromium.cpp).
#include <fstream>

#include <gtest/gtest.h>

#include <rasterpipe/compare/folder_comparison.hpp>
#include <rasterpipe/compare/html_report.hpp>
#include <rasterpipe/io/input_error.hpp>

#include "test_images.hpp"

namespace rasterpipe::compare {
namespace {

namespace fs = std::filesystem;
using testing::byteValue;
using testing::makeImage;
using testing::makePicture;
using testing::writeImage;

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// actual/ and expected/ with one entry of every status.
struct Folders {
    fs::path actual, expected;
};

Folders makeFolders(const std::string& name) {
    fs::path root = testing::scratchDirectory(name);
    Folders f{root / "actual", root / "expected"};
    OIIO::ImageBuf picture = makePicture(24, 24);
    writeImage(f.expected / "same.png", picture);
    writeImage(f.actual / "same.png", picture);
    // One 8-bit step everywhere in R: over warn, under fail 0.05 -> warn.
    writeImage(f.expected / "sub" / "nearly.png", makeImage(16, 16, 3, [](int, int, int) { return byteValue(100); }));
    writeImage(f.actual / "sub" / "nearly.png", makeImage(16, 16, 3, [](int, int, int c) { return byteValue(c == 0 ? 101 : 100); }));
    // A changed square -> fail.
    writeImage(f.expected / "changed.png", picture);
    writeImage(f.actual / "changed.png", makeImage(24, 24, 3, [](int x, int y, int) { return x < 4 && y < 4 ? 1.0f : 0.0f; }));
    writeImage(f.expected / "gone.png", picture);  // missing from actual
    writeImage(f.actual / "new.png", picture);     // no reference
    writeImage(f.expected / "resized.png", makePicture(24, 24));
    writeImage(f.actual / "resized.png", makePicture(24, 20));  // trouble
    // Not images, or hidden: ignored.
    std::ofstream(f.actual / "log.txt") << "render log";
    writeImage(f.actual / ".partial.tmp1.png", picture);
    return f;
}

Thresholds loose() {
    Thresholds t;
    t.fail = 0.05;
    return t;
}

const FolderEntry& entryFor(const FolderComparison& result, const std::string& path) {
    for (const FolderEntry& e : result.entries)
        if (e.relativePath == path) return e;
    throw std::runtime_error("no entry " + path);
}

TEST(FolderComparison, ClassifiesEveryEntry) {
    Folders f = makeFolders("Classify");
    FolderComparison result = compareFolders(f.actual, f.expected, loose());
    ASSERT_EQ(result.entries.size(), 6u);
    EXPECT_EQ(entryFor(result, "same.png").status, EntryStatus::Pass);
    EXPECT_EQ(entryFor(result, "sub/nearly.png").status, EntryStatus::Warn);
    EXPECT_EQ(entryFor(result, "changed.png").status, EntryStatus::Fail);
    EXPECT_EQ(entryFor(result, "gone.png").status, EntryStatus::Missing);
    EXPECT_EQ(entryFor(result, "new.png").status, EntryStatus::NoReference);
    const FolderEntry& resized = entryFor(result, "resized.png");
    EXPECT_EQ(resized.status, EntryStatus::Trouble);
    EXPECT_NE(resized.message.find("differ in size"), std::string::npos) << resized.message;
    EXPECT_EQ(result.failures(), 4u);  // fail, missing, no reference, trouble
    EXPECT_TRUE(result.anyTrouble());
}

TEST(FolderComparison, AMissingFolderIsAnInputError) {
    fs::path root = testing::scratchDirectory("MissingFolder");
    EXPECT_THROW(compareFolders(root / "nope", root, Thresholds{}), InputError);
}

TEST(HtmlReport, HasOneRowPerFailureAndEmbedsEveryPicture) {
    Folders f = makeFolders("Report");
    std::string html = renderHtmlReport(compareFolders(f.actual, f.expected, loose()));
    EXPECT_EQ(occurrences(html, "<tr class=\"failure\""), 4u);
    EXPECT_EQ(occurrences(html, "<tr class=\"passed\""), 2u);
    // Self-contained: every picture is a data: URI, nothing is fetched.
    EXPECT_EQ(occurrences(html, " src=\""), occurrences(html, " src=\"data:image/png;base64,"));
    // changed.png: expected, actual and difference; gone.png: expected; new.png: actual;
    // resized.png: expected and actual.
    EXPECT_EQ(occurrences(html, "<img "), 3u + 1u + 1u + 2u);
    EXPECT_EQ(occurrences(html, "<link"), 0u);
    EXPECT_EQ(occurrences(html, "<script src"), 0u);
}

TEST(HtmlReport, EscapesNames) {
    EXPECT_EQ(escapeHtml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
}

}  // namespace
}  // namespace rasterpipe::compare
