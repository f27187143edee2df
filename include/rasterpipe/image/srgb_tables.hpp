// Table-driven forms of the sRGB transfer function (srgb.hpp) that return exactly what the
// formulas return, for the two places that evaluate them millions of times: the 8-bit encode
// of every output pixel, and the decode of every texel of an 8-bit colour texture.
//
// Implements: encodeSrgb8(x) == quantizeUnorm8(encodeSrgb(x)) for every float x, by a table
// of the floats where the quantized value steps up, indexed by the float's top 16 bits (found
// once, ~1 ms, by bisection over the floats with the formula itself, so they are exact as
// long as the formula is monotonic in x — glibc's pow is correctly rounded, hence monotonic;
// tests/image/test_srgb_tables.cpp checks all 1,065,353,217 floats of [0, 1], and every
// float near each step); and decodeSrgbTexel(v), which returns
// float(decodeSrgb(v)) from a 256-entry table when v is one of the 256 values k / 255.0f an
// 8-bit image decodes to, and evaluates the formula otherwise.
// Does not implement: other bit depths through tables (16-bit texels take the formula).
// Why: pow per channel was 6 M calls (~120 ms) per 1920×1080 frame encoded, and 3 M per
// 1024² texture loaded.
#pragma once

#include <cstdint>

namespace rasterpipe {

// quantizeUnorm8(encodeSrgb(linear)), bit for bit; NaN and values outside [0, 1] included.
std::uint8_t encodeSrgb8(float linear);

// static_cast<float>(decodeSrgb(encoded)), bit for bit.
float decodeSrgbTexel(float encoded);

}  // namespace rasterpipe
