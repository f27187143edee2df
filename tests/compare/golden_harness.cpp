// The golden-test workflow end to end, on a scratch "repository": the ctest driver
// (tools/golden/golden-test.cmake) and tools/update-golden, with a stand-in renderer whose
// "scene" is a picture it copies, so that this tests the harness and the real
// `rasterpipe compare`, not the renderer. Checks: a missing reference fails and says how to
// create it; update-golden creates it ("new reference"), keeps it when nothing changed
// ("unchanged"), and replaces it saying what changed; a changed picture fails the test with
// the summary and the paths of the actual, difference and side-by-side pictures; loosened
// thresholds are honoured; the docs table check catches a stale table; the two tests of an
// image render with `--backend tiled` and `--backend reference` into pictures of their own,
// and update-golden renders references with the reference back end.
#include <fstream>
#include <iostream>
#include <string>

#include "run_command.hpp"
#include "test_images.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rasterpipe::compare::testing;

int failures = 0;

void check(bool condition, const std::string& what, const CommandResult& r) {
    std::cout << (condition ? "ok: " : "FAILED: ") << what << "\n";
    if (!condition) {
        ++failures;
        std::cout << "  exit " << r.exitCode << "\n  stdout: " << r.out << "\n  stderr: " << r.err << "\n";
    }
}

bool has(const CommandResult& r, const std::string& text) {
    return r.out.find(text) != std::string::npos || r.err.find(text) != std::string::npos;
}

void writeText(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

}  // namespace

int main() {
    const fs::path source = RASTERPIPE_SOURCE_DIR;
    const fs::path root = scratchDirectory("golden-harness");
    const fs::path repo = root / "repo", build = root / "build", golden = build / "golden";
    fs::create_directories(golden);

    // The stand-in renderer: `render SCENE -o OUT ...` copies SCENE and logs its arguments;
    // everything else is the real rasterpipe.
    const fs::path renderer = root / "fake-rasterpipe";
    const fs::path renderLog = root / "render.log";
    writeText(renderer, "#!/bin/sh\nif [ \"$1\" = render ]; then echo \"$@\" > " + shellQuote(renderLog.string()) +
                            "; cp \"$2\" \"$4\"; exit $?; fi\nexec " + shellQuote(RASTERPIPE_CLI) + " \"$@\"\n");
    auto lastRenderEndsWith = [&](const std::string& tail) {
        std::string line = readFile(renderLog);
        while (!line.empty() && line.back() == '\n') line.pop_back();
        return line.size() >= tail.size() && line.compare(line.size() - tail.size(), tail.size(), tail) == 0;
    };
    fs::permissions(renderer, fs::perms::owner_all);

    OIIO::ImageBuf picture = makePicture(40, 30);
    writeImage(repo / "scenes" / "pic.png", picture);
    writeImage(repo / "scenes" / "pic2.png", picture);
    auto manifest = [&](const std::string& name, const std::string& scene, const std::string& fail,
                        const std::string& failPercent) {
        writeText(golden / (name + ".golden.cmake"),
                  "set(GOLDEN_NAME [=[" + name + "]=])\nset(GOLDEN_SCENE [=[" + scene + "]=])\n"
                  "set(GOLDEN_SOURCE_DIR [=[" + repo.string() + "]=])\nset(GOLDEN_BINARY_DIR [=[" + build.string() +
                  "]=])\nset(GOLDEN_OUTPUT_DIR [=[" + golden.string() + "]=])\nset(GOLDEN_RASTERPIPE [=[" +
                  renderer.string() + "]=])\nset(GOLDEN_FAIL [=[" + fail + "]=])\nset(GOLDEN_FAILPERCENT [=[" +
                  failPercent + "]=])\nset(GOLDEN_HARDFAIL [=[inf]=])\nset(GOLDEN_WARN [=[1e-6]=])\n"
                  "set(GOLDEN_WARNPERCENT [=[0]=])\nset(GOLDEN_REASON [=[test]=])\nset(GOLDEN_RENDER_ARGS [=[--width]=] [=[40]=])\n");
    };
    manifest("exact", "scenes/pic.png", "1e-6", "0");
    manifest("loose", "scenes/pic2.png", "0.5", "5");
    writeText(golden / "index.txt", "exact\nloose\n");

    auto test = [&](const std::string& name, const std::string& backend = "tiled") {
        // (cmake reads -D only before -P.)
        return runCommand("cmake -DGOLDEN_MANIFEST=" + shellQuote((golden / (name + ".golden.cmake")).string()) +
                              " -DGOLDEN_MODE=test" + (backend.empty() ? "" : " -DGOLDEN_BACKEND=" + backend) +
                              " -P " + shellQuote((source / "tools/golden/golden-test.cmake").string()),
                          root);
    };
    auto update = [&](const std::string& names) {
        return runCommand("bash " + shellQuote((source / "tools/update-golden").string()) + " --no-build --build-dir " +
                              shellQuote(build.string()) + " " + names,
                          root);
    };

    CommandResult r = test("exact");
    check(r.exitCode != 0 && has(r, "there is no reference tests/golden/exact.png") && has(r, "tools/update-golden"),
          "a missing reference fails and says how to create it", r);

    r = update("--all");
    check(r.exitCode == 0 && has(r, "exact: new reference tests/golden/exact.png") && has(r, "loose: new reference"),
          "update-golden --all creates the references", r);
    check(fs::exists(repo / "tests/golden/exact.png"), "the reference is in tests/golden/", r);
    check(lastRenderEndsWith("--width 40 --backend reference"), "update-golden renders with the reference back end", r);

    r = test("exact");
    check(r.exitCode == 0 && has(r, "golden.exact: PASS: "), "the test passes against its new reference", r);
    check(lastRenderEndsWith("--width 40 --backend tiled") && fs::exists(golden / "exact.actual.png"),
          "golden.NAME renders with the tiled back end to NAME.actual.png", r);
    r = test("exact", "reference");
    check(r.exitCode == 0 && has(r, "golden-reference.exact: PASS: "), "golden-reference.NAME passes too", r);
    check(lastRenderEndsWith("--width 40 --backend reference") && fs::exists(golden / "exact.reference.actual.png"),
          "golden-reference.NAME renders with the reference back end to NAME.reference.actual.png", r);
    r = test("exact", "");
    check(r.exitCode != 0 && has(r, "GOLDEN_BACKEND must be tiled or reference"), "a test without a back end is refused", r);

    r = update("exact");
    check(r.exitCode == 0 && has(r, "exact: unchanged"), "update-golden keeps an unchanged reference", r);

    r = update("nonesuch");
    check(r.exitCode == 2 && has(r, "no golden test named 'nonesuch'"), "update-golden refuses an unknown name", r);

    // The renderer now draws one pixel differently.
    OIIO::ImageBuf changed = makePicture(40, 30);
    float white[3] = {1.0f, 1.0f, 1.0f};
    changed.setpixel(7, 3, white, 3);
    writeImage(repo / "scenes" / "pic.png", changed);
    writeImage(repo / "scenes" / "pic2.png", changed);

    r = test("exact");
    check(r.exitCode != 0 && has(r, "FAIL: ") && has(r, "1 of 1200 pixels") && has(r, "; worst ") &&
              has(r, "actual:       " + (golden / "exact.actual.png").string()) &&
              has(r, "difference:   " + (golden / "exact.diff.png").string()) &&
              has(r, "side by side: " + (golden / "exact.side.png").string()),
          "a changed picture fails with the summary and the three paths", r);
    check(fs::exists(golden / "exact.actual.png") && fs::exists(golden / "exact.diff.png") &&
              fs::exists(golden / "exact.side.png"),
          "the actual, difference and side-by-side pictures exist", r);

    r = test("exact", "reference");
    check(r.exitCode != 0 && has(r, "golden-reference.exact: the picture differs") &&
              has(r, "actual:       " + (golden / "exact.reference.actual.png").string()) &&
              has(r, "side by side: " + (golden / "exact.reference.side.png").string()) &&
              !has(r, "fix the back end"),
          "golden-reference.NAME fails with its own pictures", r);
    r = test("exact");
    check(has(r, "If golden-reference.exact passes, the tiled back end differs"),
          "golden.NAME's failure says to fix the tiled back end when the reference back end passes", r);

    r = test("loose");
    check(r.exitCode == 0 && has(r, "WARN: "), "loosened thresholds (fail 0.5, 5%) let one pixel through as a warning", r);

    r = update("exact");
    check(r.exitCode == 0 && has(r, "exact: updated tests/golden/exact.png (beyond the test's thresholds") &&
              has(r, "new vs old: FAIL: "),
          "update-golden replaces the reference and says what changed", r);
    r = test("exact");
    check(r.exitCode == 0, "the test passes against the updated reference", r);

    // The docs check: a stale table fails, the written table passes.
    const fs::path docs = root / "golden-tests.md", table = root / "table.md";
    const std::string begin = "<!-- golden-table:begin (generated by tools/update-golden --docs) -->\n";
    writeText(table, "| Test |\n|---|\n| `exact` |\n");
    writeText(docs, "# Golden\n\n" + begin + "| Test |\n|---|\n<!-- golden-table:end -->\ntail\n");
    const std::string docsTool = " -P " + shellQuote((source / "tools/golden/docs-table.cmake").string());
    const std::string docsArgs = "cmake -DGOLDEN_TABLE=" + shellQuote(table.string()) + " -DGOLDEN_DOCS=" + shellQuote(docs.string());
    r = runCommand(docsArgs + " -DGOLDEN_MODE=check" + docsTool, root);
    check(r.exitCode != 0 && has(r, "out of date") && has(r, "tools/update-golden --docs"), "a stale docs table fails the check", r);
    r = runCommand(docsArgs + " -DGOLDEN_MODE=write" + docsTool, root);
    r = runCommand(docsArgs + " -DGOLDEN_MODE=check" + docsTool, root);
    check(r.exitCode == 0 && readFile(docs) == "# Golden\n\n" + begin + "| Test |\n|---|\n| `exact` |\n<!-- golden-table:end -->\ntail\n",
          "the written table passes and the rest of the page is kept", r);

    std::cout << (failures == 0 ? "PASSED" : "FAILED") << "\n";
    return failures == 0 ? 0 : 1;
}
