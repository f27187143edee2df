// The command-line contract of `rasterpipe compare`: exit codes (diff(1)/cmp(1): 0 pass or
// warn, 1 fail, 2 trouble), the summary line, --json, the pictures and --dir.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <rasterpipe/compare/image_comparison.hpp>

#include "run_command.hpp"
#include "test_images.hpp"

namespace rasterpipe::compare {
namespace {

namespace fs = std::filesystem;
using namespace rasterpipe::compare::testing;

class CompareCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir = scratchDirectory(std::string("cli-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        reference = dir / "reference.png";
        same = dir / "same.png";
        onePixel = dir / "one-pixel.png";
        writeImage(reference, makePicture(64, 64));
        writeImage(same, makePicture(64, 64));
        OIIO::ImageBuf changed = makePicture(64, 64);
        float red[3] = {1.0f, 0.0f, 0.0f};
        changed.setpixel(10, 20, red, 3);
        writeImage(onePixel, changed);
    }

    CommandResult compare(const std::string& arguments) {
        return runCommand(shellQuote(RASTERPIPE_CLI) + " compare " + arguments, dir);
    }

    static std::string q(const fs::path& p) { return shellQuote(p.string()); }

    fs::path dir, reference, same, onePixel;
};

TEST_F(CompareCli, IdenticalImagesPass) {
    CommandResult r = compare(q(same) + " " + q(reference));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind("PASS: ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("0 of 4096 pixels"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("PSNR inf dB; SSIM 1\n"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);  // one summary line
}

TEST_F(CompareCli, OnePixelChangeFailsAtTheDefaults) {
    CommandResult r = compare(q(onePixel) + " " + q(reference));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(r.out.rfind("FAIL: ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("1 of 4096 pixels (0.0244%) over fail 1e-06"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("at (10, 20) channel"), std::string::npos) << r.out;
}

// The case: 1 pixel of 4096 is 0.0244%.
TEST_F(CompareCli, OnePixelChangePassesWithinFailPercentAndFailsAtHardFail) {
    CommandResult within = compare(q(onePixel) + " " + q(reference) + " --fail 0.1 --failpercent 0.03 --warnpercent 0.03");
    EXPECT_EQ(within.exitCode, 0) << within.out << within.err;
    EXPECT_EQ(within.out.rfind("PASS: ", 0), 0u) << within.out;
    CommandResult hard = compare(q(onePixel) + " " + q(reference) +
                                 " --fail 0.1 --failpercent 0.03 --warnpercent 0.03 --hardfail 0.2");
    EXPECT_EQ(hard.exitCode, 1) << hard.out << hard.err;
    EXPECT_NE(hard.out.find("> hardfail 0.2"), std::string::npos) << hard.out;
}

// SSIM of the one-pixel change is about 0.999 (printed in the summary): a bound above it
// fails, a bound below passes.
TEST_F(CompareCli, MinSSIMGatesOnTheMeanSSIM) {
    const std::string loose = " --fail 1 --warn 1";
    CommandResult below = compare(q(onePixel) + " " + q(reference) + loose + " --minssim 0.9999");
    EXPECT_EQ(below.exitCode, 1) << below.out << below.err;
    EXPECT_NE(below.out.find("< minssim 0.9999"), std::string::npos) << below.out;
    EXPECT_EQ(compare(q(onePixel) + " " + q(reference) + loose + " --minssim 0.99").exitCode, 0);
}

TEST_F(CompareCli, WarnExitsZero) {
    CommandResult r = compare(q(onePixel) + " " + q(reference) + " --fail 0.1 --failpercent 0.03");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind("WARN: ", 0), 0u) << r.out;
}

TEST_F(CompareCli, AcceptsIdiffSpelling) {
    CommandResult r = compare(q(onePixel) + " " + q(reference) + " -fail 0.1 -failpercent 0.03 -warnpercent 0.03");
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST_F(CompareCli, SizeMismatchExitsTwoSayingWhich) {
    fs::path small = dir / "small.png";
    writeImage(small, makePicture(64, 48));
    CommandResult r = compare(q(small) + " " + q(reference));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "rasterpipe compare: the images differ in size: " + small.string() + " is 64x48, " +
                         reference.string() + " is 64x64\n");
}

TEST_F(CompareCli, ChannelMismatchExitsTwoSayingWhich) {
    fs::path rgba = dir / "rgba.png";
    writeImage(rgba, makeImage(64, 64, 4, [](int, int, int) { return 1.0f; }));
    CommandResult r = compare(q(rgba) + " " + q(reference));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("differ in channel count: " + rgba.string() + " has 4 channels (R,G,B,A), " +
                         reference.string() + " has 3 channels (R,G,B)"),
              std::string::npos)
        << r.err;
}

TEST_F(CompareCli, UnreadableFileExitsTwo) {
    CommandResult r = compare(q(dir / "absent.png") + " " + q(reference));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "rasterpipe compare: " + (dir / "absent.png").string() + ": no such file\n");
}

TEST_F(CompareCli, BadOptionsExitTwo) {
    EXPECT_EQ(compare(q(same) + " " + q(reference) + " --fail abc").exitCode, 2);
    EXPECT_EQ(compare(q(same) + " " + q(reference) + " --failpercent 150").exitCode, 2);
    EXPECT_EQ(compare(q(same) + " " + q(reference) + " --frobnicate").exitCode, 2);
    EXPECT_EQ(compare(q(same)).exitCode, 2);
    EXPECT_EQ(compare("--help").exitCode, 0);
}

TEST_F(CompareCli, JsonForMachines) {
    CommandResult r = compare(q(onePixel) + " " + q(reference) + " --json");
    EXPECT_EQ(r.exitCode, 1);
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["verdict"], "fail");
    EXPECT_EQ(j["pixels"], 4096);
    EXPECT_EQ(j["pixels_over_fail"], 1);
    EXPECT_EQ(j["max_error_at"]["x"], 10);
    EXPECT_EQ(j["max_error_at"]["y"], 20);
    EXPECT_TRUE(j["thresholds"]["hardfail"].is_null());  // infinite
    EXPECT_GT(j["psnr"].get<double>(), 0.0);
    EXPECT_LT(j["ssim"].get<double>(), 1.0);

    CommandResult trouble = compare(q(dir / "absent.png") + " " + q(reference) + " --json");
    EXPECT_EQ(trouble.exitCode, 2);
    EXPECT_EQ(nlohmann::json::parse(trouble.out)["verdict"], "trouble");
}

TEST_F(CompareCli, WritesTheDifferenceAndSideBySidePictures) {
    fs::path diff = dir / "diff.png", side = dir / "side.png";
    CommandResult r = compare(q(onePixel) + " " + q(reference) + " --diff " + q(diff) + " --side-by-side " + q(side));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    OIIO::ImageBuf d = readImageForComparison(diff);
    EXPECT_EQ(d.spec().width, 64);
    EXPECT_EQ(d.spec().height, 64);
    OIIO::ImageBuf s = readImageForComparison(side);
    EXPECT_EQ(s.spec().width, 3 * 64 + 2 * 4);
    EXPECT_EQ(s.spec().height, 64);
}

TEST_F(CompareCli, FolderModeExitCodes) {
    fs::path actual = dir / "actual", expected = dir / "expected";
    writeImage(actual / "a.png", makePicture(32, 32));
    writeImage(expected / "a.png", makePicture(32, 32));
    CommandResult pass = compare("--dir " + q(actual) + " " + q(expected));
    EXPECT_EQ(pass.exitCode, 0) << pass.out << pass.err;
    EXPECT_NE(pass.out.find("1 images: 0 failing"), std::string::npos) << pass.out;

    writeImage(expected / "b.png", makePicture(32, 32));  // missing from actual: a failure
    fs::path report = dir / "report.html";
    CommandResult missing = compare("--dir " + q(actual) + " " + q(expected) + " --report " + q(report));
    EXPECT_EQ(missing.exitCode, 1) << missing.out << missing.err;
    EXPECT_NE(missing.out.find("MISSING: b.png"), std::string::npos) << missing.out;
    EXPECT_NE(readFile(report).find("<tr class=\"failure\" data-status=\"missing\""), std::string::npos);

    writeImage(actual / "b.png", makePicture(16, 32));  // now a size mismatch: trouble
    CommandResult trouble = compare("--dir " + q(actual) + " " + q(expected) + " --json");
    EXPECT_EQ(trouble.exitCode, 2) << trouble.out << trouble.err;
    nlohmann::json j = nlohmann::json::parse(trouble.out);
    EXPECT_EQ(j["entries"][1]["status"], "trouble");

    EXPECT_EQ(compare("--dir " + q(actual) + " " + q(dir / "nope")).exitCode, 2);
    EXPECT_EQ(compare("--dir " + q(actual) + " " + q(expected) + " --diff " + q(dir / "d.png")).exitCode, 2);
}

}  // namespace
}  // namespace rasterpipe::compare
