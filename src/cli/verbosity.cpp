#include "verbosity.hpp"

namespace rasterpipe::cli {

Verbosity& verbosity() {
    static Verbosity setting;
    return setting;
}

}  // namespace rasterpipe::cli
