// `rasterpipe compare`: not implemented yet (see the issue that owns it).
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace rasterpipe::cli {

int runCompare(const Arguments&) {
    std::cerr << "rasterpipe compare: not implemented yet\n";
    return kExitBadInput;
}

}  // namespace rasterpipe::cli
