// One line of `rasterpipe orient --batch` (command_orient.cpp): the answer to one JSON
// request line, exposed so that fuzz/fuzz_orient_batch.cpp can feed it arbitrary lines.
//
// Implements: nothing beyond the declaration; the contract is command_orient.cpp's: every
// input line, however malformed, gets exactly one line of JSON back, either the requested
// representations or {"error": "..."}, and never ends the batch.
// Does not implement: reading standard input (runBatch does, line by line).
#pragma once

#include <string>
#include <string_view>

namespace rasterpipe::cli {

// `line` without its end-of-line; the result without one.
std::string batchLine(std::string_view line);

}  // namespace rasterpipe::cli
