#include "commands.hpp"
namespace rasterpipe::cli { int runRender(const Arguments&) { return 2; } }
