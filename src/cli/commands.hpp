// One subcommand per file (command_<name>.cpp). Each defines its options on the CLI11
// subcommand `command` (arguments.hpp has the shared ones) and returns the function that runs
// it once the command line is parsed. A runner returns an exit code from exit_codes.hpp; an
// InputError thrown out of it is reported by main() with exit code 2.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rasterpipe::cli {

using CommandRunner = std::function<int()>;

CommandRunner defineRenderCommand(CLI::App& command);   // command_render.cpp
CommandRunner defineOrientCommand(CLI::App& command);   // command_orient.cpp
CommandRunner defineCompareCommand(CLI::App& command);  // command_compare.cpp (runs in the OpenImageIO module)
CommandRunner defineTraceCommand(CLI::App& command);    // command_trace.cpp
CommandRunner defineStagesCommand(CLI::App& command);   // command_stages.cpp
CommandRunner defineBenchCommand(CLI::App& command);    // command_bench.cpp
CommandRunner defineAnimateCommand(CLI::App& command);  // command_animate.cpp
CommandRunner defineDriftCommand(CLI::App& command);    // command_drift.cpp
CommandRunner defineThumbnailCommand(CLI::App& command);  // command_thumbnail.cpp
CommandRunner defineThumbnailsCommand(CLI::App& command);  // command_thumbnails.cpp
CommandRunner defineTurntableCommand(CLI::App& command);  // command_turntable.cpp

// compare's words with idiff's one-dash spellings ("-fail") made CLI11's ("--fail").
std::vector<std::string> withIdiffSpellings(std::vector<std::string> words);  // command_compare.cpp

}  // namespace rasterpipe::cli
