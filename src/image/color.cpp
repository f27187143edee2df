#include <rasterpipe/image/color.hpp>

#include <rasterpipe/image/srgb.hpp>

namespace rasterpipe {

namespace {
int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}
}  // namespace

std::optional<Vec4f> parseHexColor(std::string_view text) {
    if ((text.size() != 7 && text.size() != 9) || text[0] != '#') return std::nullopt;
    float channels[4] = {1, 1, 1, 1};
    for (std::size_t i = 0; i * 2 + 1 < text.size(); ++i) {
        int hi = hexDigit(text[1 + i * 2]), lo = hexDigit(text[2 + i * 2]);
        if (hi < 0 || lo < 0) return std::nullopt;
        channels[i] = static_cast<float>(hi * 16 + lo) / 255.0f;
    }
    return Vec4f{channels[0], channels[1], channels[2], channels[3]};
}

Vec4f srgbToLinear(Vec4f encoded) {
    return {static_cast<float>(decodeSrgb(encoded.x)), static_cast<float>(decodeSrgb(encoded.y)),
            static_cast<float>(decodeSrgb(encoded.z)), encoded.w};
}

}  // namespace rasterpipe
