// The HTML report of `rasterpipe compare --dir` loaded in a real headless browser (Debian's
// chromium): the page must render, its inline script must run (it sorts the failures by worst
// error, largest first, and records that on the table), and the DOM must hold exactly one
// row per failure. Exits 0 on success, 1 on failure, kSkip when chromium is not installed
// (ctest's SKIP_RETURN_CODE, so a missing browser shows as skipped, never as passed).
#include <cstdlib>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "test_images.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rasterpipe::compare::testing;

constexpr int kSkip = 77;

int failures = 0;

void check(bool condition, const std::string& what) {
    std::cout << (condition ? "ok: " : "FAILED: ") << what << "\n";
    if (!condition) ++failures;
}

std::string findChromium() {
    for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
        std::string probe = std::string("command -v ") + name + " >/dev/null 2>&1";
        if (std::system(probe.c_str()) == 0) return name;
    }
    return "";
}

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

int main() {
    std::string chromium = findChromium();
    if (chromium.empty()) {
        std::cout << "SKIPPED: chromium is not installed (apt-get install chromium, or bash tools/bootstrap test)\n";
        return kSkip;
    }
    fs::path dir = scratchDirectory("report-in-chromium");
    fs::path actual = dir / "actual", expected = dir / "expected";
    // Three failures of different sizes, one pass, one missing image (also a failure).
    OIIO::ImageBuf picture = makePicture(48, 32);
    writeImage(expected / "pass.png", picture);
    writeImage(actual / "pass.png", picture);
    for (int i = 1; i <= 3; ++i) {
        std::string name = "fail" + std::to_string(i) + ".png";
        writeImage(expected / name, picture);
        OIIO::ImageBuf changed = makePicture(48, 32);
        float grey[3] = {0.25f * i, 0.25f * i, 0.25f * i};  // worst error grows with i
        for (int x = 0; x < 4 * i; ++x) changed.setpixel(x, 5, grey, 3);
        writeImage(actual / name, changed);
    }
    writeImage(expected / "missing.png", picture);
    fs::path report = dir / "report.html";
    CommandResult compare = runCommand(shellQuote(RASTERPIPE_CLI) + " compare --dir " + shellQuote(actual.string()) + " " +
                                           shellQuote(expected.string()) + " --report " + shellQuote(report.string()),
                                       dir);
    check(compare.exitCode == 1, "rasterpipe compare --dir exits 1 (got " + std::to_string(compare.exitCode) + ")");
    check(fs::exists(report), "the report was written");

    fs::path profile = dir / "chromium-profile";
    fs::create_directories(profile);
    std::string browser = "timeout 120 " + chromium +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --user-data-dir=" + shellQuote(profile.string());
    CommandResult dom = runCommand(browser + " --dump-dom " + shellQuote("file://" + report.string()), dir);
    check(dom.exitCode == 0, "chromium --dump-dom exits 0 (got " + std::to_string(dom.exitCode) + ")");
    if (dom.exitCode != 0) std::cout << dom.err << "\n";
    check(dom.out.find("</html>") != std::string::npos, "chromium returned a whole document");
    check(occurrences(dom.out, "<tr class=\"failure\"") == 4, "one row per failure: 4 (got " +
                                                                  std::to_string(occurrences(dom.out, "<tr class=\"failure\"")) + ")");
    check(occurrences(dom.out, "<tr class=\"passed\"") == 1, "one row for the passing image");
    // Only the script writes these: proof it ran in the browser.
    check(dom.out.find("data-sorted-by=\"error\"") != std::string::npos &&
              dom.out.find("data-sort-direction=\"descending\"") != std::string::npos,
          "the inline script sorted the failures by error");
    // Row order after sorting: missing (cannot be compared: Infinity) first, then fail3, 2, 1.
    std::vector<std::string> order;
    std::regex rowName("<tr class=\"failure\"[^>]*data-name=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(dom.out.begin(), dom.out.end(), rowName); it != std::sregex_iterator(); ++it) {
        order.push_back((*it)[1]);
    }
    std::string shown;
    for (const std::string& name : order) shown += name + " ";
    check(order == std::vector<std::string>{"missing.png", "fail3.png", "fail2.png", "fail1.png"},
          "failures sorted by worst error, largest first: " + shown);
    check(occurrences(dom.out, "<img ") == 3 * 3 + 1, "expected, actual and difference for each failed comparison, the expected image for the missing one");

    // A screenshot for people (and proof the page paints); not compared with anything.
    fs::path screenshot = dir / "report.png";
    CommandResult shot = runCommand(browser + " --window-size=1280,1600 --screenshot=" + shellQuote(screenshot.string()) +
                                        " " + shellQuote("file://" + report.string()),
                                    dir);
    check(shot.exitCode == 0 && fs::exists(screenshot) && fs::file_size(screenshot) > 0,
          "chromium painted a screenshot: " + screenshot.string());

    std::cout << (failures == 0 ? "PASSED" : "FAILED") << "\n";
    return failures == 0 ? 0 : 1;
}
