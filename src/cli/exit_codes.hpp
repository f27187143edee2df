// The exit codes of every `rasterpipe` command, documented in README.md ("Exit codes").
// They follow diff(1) and cmp(1) so that scripts can tell a difference from trouble.
#pragma once

namespace rasterpipe::cli {

inline constexpr int kExitSuccess = 0;        // done (for `compare`: pass or warn)
inline constexpr int kExitFailure = 1;        // `compare`: the images differ beyond the thresholds
inline constexpr int kExitBadInput = 2;       // bad command line, unreadable or invalid input file
inline constexpr int kExitInternalError = 3;  // a bug in rasterpipe: please report it
// An incomplete installation: the OpenImageIO module (librasterpipe_oiio.so, beside the
// executable or in lib/rasterpipe) is missing or cannot be loaded; oiio/oiio_module.hpp.
inline constexpr int kExitMissingModule = 4;

}  // namespace rasterpipe::cli
