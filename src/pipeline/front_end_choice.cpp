#include "front_end_choice.hpp"

#include <fstream>
#include <string>

namespace rasterpipe {

bool isDebuggerAttached() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("TracerPid:", 0) == 0) return std::stol(line.substr(10)) != 0;
    }
    return false;
}

bool runsStepwiseFrontEnd(const RenderOptions& options) {
    if (options.observer) return true;
    switch (options.frontEnd) {
        case FrontEnd::Stepwise: return true;
        case FrontEnd::Fused: return false;
        case FrontEnd::Automatic: break;
    }
    return isDebuggerAttached();
}

}  // namespace rasterpipe
