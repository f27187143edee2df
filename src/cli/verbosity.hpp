// --quiet and --verbose, which every command takes (main.cpp adds them to each one): how much a
// command says besides its result and its errors.
//
// Implements: the one process-wide setting the command line chose. --quiet: no success line,
// no notes and no progress (errors are still printed, and so are the warnings of
// docs/reliability.md, "Warnings": they say that the output is not what the input asked for,
// which a script that silences chatter still needs to see); --verbose: the stage times and details the command has (render's and
// bench's --stats, per-frame times for animate, load and render times for trace and stages).
// Does not implement: what each command prints; each asks quiet() or verbose().
#pragma once

namespace rasterpipe::cli {

struct Verbosity {
    bool quiet = false;
    bool verbose = false;
};

// The setting of this process; main() fills it from the command line before a command runs.
Verbosity& verbosity();

inline bool quiet() { return verbosity().quiet; }
inline bool verbose() { return verbosity().verbose && !verbosity().quiet; }

}  // namespace rasterpipe::cli
