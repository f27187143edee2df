// One function per subcommand, each in its own file (command_<name>.cpp). `args` holds the
// words after the subcommand's name. Each returns an exit code from exit_codes.hpp; an
// InputError thrown out of a command is reported by main() with exit code 2.
#pragma once

#include <string>
#include <vector>

namespace rasterpipe::cli {

using Arguments = std::vector<std::string>;

int runRender(const Arguments& args);   // command_render.cpp
int runOrient(const Arguments& args);   // command_orient.cpp
int runCompare(const Arguments& args);  // command_compare.cpp (runs in the OpenImageIO module)
int runTrace(const Arguments& args);    // command_trace.cpp
int runStages(const Arguments& args);   // command_stages.cpp
int runBench(const Arguments& args);    // command_bench.cpp
int runAnimate(const Arguments& args);  // command_animate.cpp
int runDrift(const Arguments& args);    // command_drift.cpp

}  // namespace rasterpipe::cli
