#include <rasterpipe/compare/html_report.hpp>

#include <cmath>
#include <optional>

#include <rasterpipe/compare/base64.hpp>
#include <rasterpipe/compare/difference_picture.hpp>
#include <rasterpipe/compare/display_image.hpp>
#include <rasterpipe/compare/image_output.hpp>
#include <rasterpipe/compare/summary.hpp>
#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::compare {

namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; background: #fafafa; color: #222; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.5em; }
table { border-collapse: collapse; margin-top: 0.5em; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }
th[data-key] { cursor: pointer; background: #eee; user-select: none; }
th[aria-sort=descending]::after { content: " \25BC"; } th[aria-sort=ascending]::after { content: " \25B2"; }
td.number { text-align: right; font-variant-numeric: tabular-nums; }
.status-fail, .status-missing, .status-no-reference, .status-trouble { color: #b00020; font-weight: bold; }
.status-warn { color: #a06000; } .status-pass { color: #1b6e20; }
figure { display: inline-block; margin: 0 0.4em 0 0; } figcaption { font-size: 0.8em; color: #555; }
td.pictures { white-space: nowrap; }
img { min-width: 160px; max-width: 26vw; height: auto; image-rendering: pixelated; border: 1px solid #999; }
code { background: #eee; padding: 0 0.2em; }
)";

// Sorting: each sortable header names a data-* attribute of the rows; values are numbers
// (Infinity for entries that could not be compared) or, for "name", text.
constexpr const char* kScript = R"(
(function () {
  function sortTable(table, key, direction) {
    var body = table.tBodies[0];
    var rows = Array.prototype.slice.call(body.rows);
    var factor = direction === "descending" ? -1 : 1;
    rows.sort(function (a, b) {
      var x = a.dataset[key], y = b.dataset[key];
      if (key !== "name") {
        x = x === "" ? -Infinity : Number(x);
        y = y === "" ? -Infinity : Number(y);
      }
      if (x < y) return -factor;
      if (x > y) return factor;
      return a.dataset.name < b.dataset.name ? -1 : 1;
    });
    rows.forEach(function (row) { body.appendChild(row); });
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (cell) {
      if (cell.dataset.key === key) cell.setAttribute("aria-sort", direction);
      else cell.removeAttribute("aria-sort");
    });
    table.dataset.sortedBy = key;
    table.dataset.sortDirection = direction;
  }
  Array.prototype.forEach.call(document.querySelectorAll("table.sortable"), function (table) {
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (cell) {
      if (!cell.dataset.key) return;
      cell.addEventListener("click", function () {
        var same = table.dataset.sortedBy === cell.dataset.key;
        var next = same && table.dataset.sortDirection === "descending" ? "ascending" : "descending";
        if (!same && cell.dataset.key === "name") next = "ascending";
        sortTable(table, cell.dataset.key, next);
      });
    });
  });
  var failures = document.getElementById("failures");
  if (failures) sortTable(failures, "error", "descending");
})();
)";

std::string attributeNumber(double value) {
    if (std::isnan(value)) return "";
    if (std::isinf(value)) return value > 0 ? "Infinity" : "-Infinity";
    return formatNumber(value, 17);
}

std::string pngDataUri(const OIIO::ImageBuf& image) {
    return "data:image/png;base64," + encodeBase64(encodePng(image));
}

std::string figure(const std::string& caption, const std::string& uri) {
    return "<figure><img alt=\"" + escapeHtml(caption) + "\" src=\"" + uri + "\"><figcaption>" + escapeHtml(caption) +
           "</figcaption></figure>";
}

std::optional<OIIO::ImageBuf> tryRead(const std::filesystem::path& path) {
    try {
        return readImageForComparison(path);
    } catch (const InputError&) {
        return std::nullopt;
    }
}

// The pictures of one failing entry: whatever of expected, actual, difference exists.
std::string picturesFor(const FolderComparison& folders, const FolderEntry& entry) {
    std::optional<OIIO::ImageBuf> expected, actual;
    if (entry.status != EntryStatus::NoReference) expected = tryRead(folders.expectedDir / entry.relativePath);
    if (entry.status != EntryStatus::Missing) actual = tryRead(folders.actualDir / entry.relativePath);
    std::string html;
    if (expected) html += figure("expected", pngDataUri(displayRGB(*expected)));
    if (actual) html += figure("actual", pngDataUri(displayRGB(*actual)));
    if (expected && actual && entry.comparison) {
        html += figure("difference", pngDataUri(makeDifferencePicture(*actual, *expected, folders.thresholds)));
    }
    return html;
}

std::string numberCell(double value, int digits = 3) {
    return "<td class=\"number\">" + escapeHtml(formatNumber(value, digits)) + "</td>";
}

std::string row(const FolderComparison& folders, const FolderEntry& entry, bool withPictures) {
    const std::string status = entryStatusName(entry.status);
    const std::optional<ImageComparison>& c = entry.comparison;
    std::string html = "<tr class=\"" + std::string(withPictures ? "failure" : "passed") + "\" data-status=\"" + status +
                       "\" data-name=\"" + escapeHtml(entry.relativePath.string()) + "\" data-error=\"" +
                       attributeNumber(entry.sortError()) + "\" data-over=\"" +
                       attributeNumber(c ? c->percentOverFail() : kInfinity) + "\" data-mean=\"" +
                       attributeNumber(c ? c->meanError : kInfinity) + "\" data-psnr=\"" +
                       attributeNumber(c ? c->psnr : std::nan("")) + "\" data-ssim=\"" +
                       attributeNumber(c && c->ssim ? *c->ssim : std::nan("")) + "\">";
    html += "<td><code>" + escapeHtml(entry.relativePath.string()) + "</code></td>";
    html += "<td class=\"status-" + status + "\">" + status + "</td>";
    if (c) {
        html += numberCell(c->counts.maxError);
        html += "<td class=\"number\">" + std::to_string(c->counts.pixelsOverFail) + " (" +
                escapeHtml(formatNumber(c->percentOverFail())) + "%)</td>";
        html += numberCell(c->meanError);
        html += numberCell(c->psnr, 4);
        html += c->ssim ? numberCell(*c->ssim, 5) : std::string("<td class=\"number\">n/a</td>");
    } else {
        html += "<td colspan=\"5\">" + escapeHtml(entry.message) + "</td>";
    }
    if (withPictures) html += "<td class=\"pictures\">" + picturesFor(folders, entry) + "</td>";
    return html + "</tr>\n";
}

std::string tableHead(bool withPictures) {
    std::string html =
        "<thead><tr><th data-key=\"name\">Image</th><th>Status</th><th data-key=\"error\">Worst error</th>"
        "<th data-key=\"over\">Pixels over fail</th><th data-key=\"mean\">Mean error</th>"
        "<th data-key=\"psnr\">PSNR (dB)</th><th data-key=\"ssim\">SSIM</th>";
    if (withPictures) html += "<th>Expected | actual | difference</th>";
    return html + "</tr></thead>\n";
}

}  // namespace

std::string escapeHtml(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string renderHtmlReport(const FolderComparison& folders) {
    const Thresholds& t = folders.thresholds;
    std::string title = "rasterpipe compare: " + folders.actualDir.string() + " vs " + folders.expectedDir.string();
    std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                       escapeHtml(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
    html += "<h1>" + escapeHtml(title) + "</h1>\n";
    html += "<p id=\"summary\" data-failures=\"" + std::to_string(folders.failures()) + "\">" +
            std::to_string(folders.entries.size()) + " images: " + std::to_string(folders.failures()) +
            " failing (" + std::to_string(folders.count(EntryStatus::Fail)) + " fail, " +
            std::to_string(folders.count(EntryStatus::Missing)) + " missing, " +
            std::to_string(folders.count(EntryStatus::NoReference)) + " without a reference, " +
            std::to_string(folders.count(EntryStatus::Trouble)) + " trouble), " +
            std::to_string(folders.count(EntryStatus::Warn)) + " warn, " +
            std::to_string(folders.count(EntryStatus::Pass)) + " pass.</p>\n";
    html += "<p>Actual: <code>" + escapeHtml(folders.actualDir.string()) + "</code>, expected: <code>" +
            escapeHtml(folders.expectedDir.string()) + "</code>. Thresholds: fail " + formatNumber(t.fail) +
            ", failpercent " + formatNumber(t.failPercent) + "%, hardfail " + formatNumber(t.hardFail) + ", warn " +
            formatNumber(t.warn) + ", warnpercent " + formatNumber(t.warnPercent) + "%, hardwarn " +
            formatNumber(t.hardWarn) +
            ". Values are per channel in 0..1. The difference picture paints each differing pixel in the "
            "turbo colour map (blue small, red the worst) over the dimmed expected image; pixels under the "
            "fail threshold are half transparent. Click a column header to sort.</p>\n";

    html += "<h2>Failures</h2>\n";
    if (folders.failures() == 0) html += "<p id=\"no-failures\">No failures.</p>\n";
    html += "<table id=\"failures\" class=\"sortable\">\n" + tableHead(true) + "<tbody>\n";
    for (const FolderEntry& entry : folders.entries) {
        if (entry.failed()) html += row(folders, entry, true);
    }
    html += "</tbody>\n</table>\n";

    html += "<h2>Passed (and warnings)</h2>\n<table id=\"passed\" class=\"sortable\">\n" + tableHead(false) +
            "<tbody>\n";
    for (const FolderEntry& entry : folders.entries) {
        if (!entry.failed()) html += row(folders, entry, false);
    }
    html += "</tbody>\n</table>\n<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
    return html;
}

void writeHtmlReport(const std::filesystem::path& path, const FolderComparison& folders) {
    writeTextFileAtomically(path, renderHtmlReport(folders));
}

}  // namespace rasterpipe::compare
