#include "threshold_arguments.hpp"

#include "arguments.hpp"

namespace rasterpipe::cli {

double parseThreshold(const std::string& option, const std::string& text) {
    if (text == "inf" || text == "infinity") return compare::kInfinity;
    return parseDouble(option, text);
}

void addThresholdOptions(CLI::App& command, compare::Thresholds& thresholds, const std::string& prefix,
                         const std::string& group, const std::string& failAlias) {
    auto add = [&](const std::string& names, const std::string& description, double& target) {
        addValueOption(command, names, "X", description,
                       [&target](const std::string& option, const std::string& text) { target = parseThreshold(option, text); })
            ->group(group);
    };
    const std::string dashes = "--" + prefix;
    add((failAlias.empty() ? "" : failAlias + ",") + dashes + "fail", "per-channel difference a pixel fails at (1e-6)",
        thresholds.fail);
    add(dashes + "failpercent", "percentage of pixels allowed to fail (0)", thresholds.failPercent);
    add(dashes + "hardfail", "fail if any channel of any pixel differs by more (inf)", thresholds.hardFail);
    add(dashes + "warn", "per-channel difference a pixel warns at (1e-6)", thresholds.warn);
    add(dashes + "warnpercent", "percentage of pixels allowed to warn (0)", thresholds.warnPercent);
    add(dashes + "hardwarn", "warn if any channel of any pixel differs by more (inf)", thresholds.hardWarn);
    addValueOption(command, dashes + "minssim", "S", "also fail when the mean SSIM is below S (not idiff's; unchecked by default)",
                   [&thresholds](const std::string& option, const std::string& text) {
                       thresholds.minSSIM = parseDouble(option, text);
                   })
        ->group(group);
}

}  // namespace rasterpipe::cli
