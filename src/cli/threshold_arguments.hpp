// The thresholds of an image comparison on the command line, with idiff's names, meanings and
// defaults (compare/thresholds.hpp, docs/compare.md), declared once for every command that
// compares: `compare` (--fail, --failpercent, …) and `render --reference` (the same words
// after "--reference-": --reference-fail, --reference-failpercent, …).
//
// Implements: declaring the seven options on a command and parsing their values ("inf" is a
// value). Does not implement: checking them together (compare::validateThresholds, called by
// the command once the line is parsed) or the comparison (src/compare).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <rasterpipe/compare/thresholds.hpp>

namespace rasterpipe::cli {

// Declares `--<prefix>fail`, `--<prefix>failpercent`, `--<prefix>hardfail`, `--<prefix>warn`,
// `--<prefix>warnpercent`, `--<prefix>hardwarn` and `--<prefix>minssim` into `thresholds`, in
// the help group `group`. `failAlias`, when not empty, is a second name of the fail threshold.
void addThresholdOptions(CLI::App& command, compare::Thresholds& thresholds, const std::string& prefix,
                         const std::string& group, const std::string& failAlias = "");

// A threshold's value: a number, or "inf"/"infinity". Throws InputError naming `option`.
double parseThreshold(const std::string& option, const std::string& text);

}  // namespace rasterpipe::cli
