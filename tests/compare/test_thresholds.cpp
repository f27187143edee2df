// The verdict rule, checked against idiff's rule worked by hand.
#include <gtest/gtest.h>

#include <rasterpipe/compare/thresholds.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::compare {
namespace {

ThresholdCounts countsOf(std::uint64_t pixels, std::uint64_t overFail, std::uint64_t overWarn, double maxError) {
    ThresholdCounts counts;
    counts.pixels = pixels;
    counts.pixelsOverFail = overFail;
    counts.pixelsOverWarn = overWarn;
    counts.maxError = maxError;
    return counts;
}

TEST(Thresholds, DefaultsAreIdiffs) {
    Thresholds t;
    EXPECT_EQ(t.fail, 1e-6);
    EXPECT_EQ(t.failPercent, 0.0);
    EXPECT_EQ(t.hardFail, kInfinity);
    EXPECT_EQ(t.warn, 1e-6);
    EXPECT_EQ(t.warnPercent, 0.0);
    EXPECT_EQ(t.hardWarn, kInfinity);
}

TEST(Thresholds, NoPixelOverMeansPass) {
    EXPECT_EQ(decideVerdict(countsOf(100, 0, 0, 0.0), Thresholds{}), Verdict::Pass);
}

TEST(Thresholds, OnePixelOverFailsAtZeroPercent) {
    EXPECT_EQ(decideVerdict(countsOf(100, 1, 1, 0.5), Thresholds{}), Verdict::Fail);
}

TEST(Thresholds, FailPercentAllowsUpToItsShareInclusive) {
    Thresholds t;
    t.failPercent = 2.0;  // 2% of 100 pixels: 2 may fail, 3 may not
    t.warnPercent = 100.0;
    EXPECT_EQ(decideVerdict(countsOf(100, 2, 2, 0.5), t), Verdict::Pass);
    EXPECT_EQ(decideVerdict(countsOf(100, 3, 3, 0.5), t), Verdict::Fail);
}

TEST(Thresholds, HardFailOverridesFailPercent) {
    Thresholds t;
    t.failPercent = 50.0;
    t.warnPercent = 50.0;
    t.hardFail = 0.25;
    EXPECT_EQ(decideVerdict(countsOf(100, 1, 1, 0.25), t), Verdict::Pass);  // not more than hardfail
    EXPECT_EQ(decideVerdict(countsOf(100, 1, 1, 0.26), t), Verdict::Fail);
}

TEST(Thresholds, WarnWhenOnlyTheWarnRuleIsBroken) {
    Thresholds t;
    t.fail = 0.1;
    t.warn = 0.01;
    EXPECT_EQ(decideVerdict(countsOf(100, 0, 5, 0.05), t), Verdict::Warn);
    t.warnPercent = 5.0;
    EXPECT_EQ(decideVerdict(countsOf(100, 0, 5, 0.05), t), Verdict::Pass);
    t.hardWarn = 0.04;
    EXPECT_EQ(decideVerdict(countsOf(100, 0, 5, 0.05), t), Verdict::Warn);
}

TEST(Thresholds, MinSSIMFailsOnlyWhenSetAndBelow) {
    Thresholds t;
    t.fail = 1.0;
    t.warn = 1.0;
    ThresholdCounts counts = countsOf(100, 0, 0, 0.1);
    counts.ssim = 0.95;
    EXPECT_EQ(decideVerdict(counts, t), Verdict::Pass);  // unset: unchecked
    t.minSSIM = 0.95;
    EXPECT_EQ(decideVerdict(counts, t), Verdict::Pass);  // not below
    t.minSSIM = 0.96;
    EXPECT_EQ(decideVerdict(counts, t), Verdict::Fail);
    t.minSSIM = 1.5;
    EXPECT_THROW(validateThresholds(t), InputError);
}

TEST(Thresholds, RejectsNegativeAndOutOfRange) {
    Thresholds t;
    t.fail = -1.0;
    EXPECT_THROW(validateThresholds(t), InputError);
    t = Thresholds{};
    t.failPercent = 101.0;
    EXPECT_THROW(validateThresholds(t), InputError);
    EXPECT_NO_THROW(validateThresholds(Thresholds{}));
}

}  // namespace
}  // namespace rasterpipe::compare
