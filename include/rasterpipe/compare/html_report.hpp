// The one-page HTML report of `rasterpipe compare --dir ... --report report.html`.
//
// Self-contained: no external file, font, style sheet or script; every picture is a
// data:image/png;base64 URI. It holds a summary line, then a table with one row
// (<tr class="failure">) per failing entry showing expected | actual | difference, then a
// table with one row (<tr class="passed">) per passing or warning entry, without pictures.
// An inline script sorts the failures by their worst error, largest first, on load and sorts
// either table by any numeric column when its header is clicked.
//
// Not here: deciding what failed (folder_comparison.hpp).
#pragma once

#include <filesystem>
#include <string>

#include <rasterpipe/compare/folder_comparison.hpp>

namespace rasterpipe::compare {

// Reads the images of the failing entries again to draw their pictures.
std::string renderHtmlReport(const FolderComparison& folders);

// renderHtmlReport, written with writeFileAtomically.
void writeHtmlReport(const std::filesystem::path& path, const FolderComparison& folders);

// Text made safe for HTML element content and attribute values.
std::string escapeHtml(const std::string& text);

}  // namespace rasterpipe::compare
