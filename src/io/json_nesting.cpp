#include <rasterpipe/io/json_nesting.hpp>

#include <algorithm>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

std::size_t jsonNestingDepth(std::string_view text) {
    std::size_t depth = 0, deepest = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

void checkJsonNesting(std::string_view text, const std::string& file) {
    std::size_t depth = jsonNestingDepth(text);
    if (depth > kMaxJsonNesting) {
        throw InputError(file, "", "arrays and objects nest " + std::to_string(depth) + " deep, more than the limit of " +
                                       std::to_string(kMaxJsonNesting) + " (a fixed limit, docs/reliability.md, \"Limits\")");
    }
}

}  // namespace rasterpipe
