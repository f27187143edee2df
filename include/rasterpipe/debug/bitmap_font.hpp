// A built-in 5×7 pixel font for the legends of the stage pictures (`rasterpipe stages`), so
// that no font package is needed.
//
// Implements: the printable ASCII letters (lower case drawn as upper case), digits and the
// punctuation the legends use, drawn into an 8-bit sRGB image with a one-pixel shadow.
// Characters without a glyph draw as a small box. Does not implement: kerning, scaling,
// anything beyond ASCII.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include <rasterpipe/image/framebuffer.hpp>

namespace rasterpipe::debug {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;  // one pixel between characters
inline constexpr int kLineAdvance = kGlyphHeight + 3;

// Row r of the glyph for `c`: bit (4 − column) set for a lit pixel (column 0 at the left).
std::array<std::uint8_t, kGlyphHeight> glyphRows(char c);

// Draws `text` with its top-left corner at (x, y), clipped to the image; `rgb` is sRGB-encoded.
// A dark shadow one pixel down and right keeps it readable on any background.
void drawText(Srgb8Image& image, int x, int y, std::string_view text, std::array<std::uint8_t, 3> rgb);

// The width in pixels of `text` in this font.
int textWidth(std::string_view text);

}  // namespace rasterpipe::debug
