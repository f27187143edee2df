// The nesting limit of JSON input (docs/reliability.md, "Limits"): tinygltf converts a glTF
// file's "extras" and "extensions" recursively, so a file of a million '[' would overflow the
// stack. The text is scanned for its depth before any parser sees it.
// Does not implement: validating the JSON (the parsers do that, with line and column).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rasterpipe {

// Deeper than any glTF or scene file needs (a glTF file's own structure is 6 levels deep),
// shallow enough for every recursive reader.
inline constexpr std::size_t kMaxJsonNesting = 64;

// The deepest nesting of arrays and objects in `text` (strings skipped, escapes honoured).
std::size_t jsonNestingDepth(std::string_view text);

// Throws InputError naming `file` when `text` nests deeper than kMaxJsonNesting.
void checkJsonNesting(std::string_view text, const std::string& file);

}  // namespace rasterpipe
