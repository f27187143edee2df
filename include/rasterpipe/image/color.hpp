// Colours as users write them: "#RRGGBB" or "#RRGGBBAA", sRGB-encoded, straight alpha.
#pragma once

#include <optional>
#include <string_view>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

// Parses "#RRGGBB" or "#RRGGBBAA" (hex digits in either case) into encoded [0, 1] values;
// alpha is 1 when absent. Returns nothing for anything else.
std::optional<Vec4f> parseHexColor(std::string_view text);

// The same colour with its RGB converted to linear light (alpha is never encoded).
Vec4f srgbToLinear(Vec4f encoded);

}  // namespace rasterpipe
