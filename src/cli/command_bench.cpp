// `rasterpipe bench SCENE ...`: not written yet (see issue: speed).
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace rasterpipe::cli {

int runBench(const Arguments&) {
    std::cerr << "rasterpipe bench: not implemented yet\n";
    return kExitInternalError;
}

}  // namespace rasterpipe::cli
