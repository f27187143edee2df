// The sRGB transfer function, exactly as IEC 61966-2-1 defines it (the piecewise curve with
// the linear toe, not the 2.2 power approximation). Shading happens in linear light; colours
// written by users (#RRGGBB), colour textures and the PNG output are sRGB-encoded.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rasterpipe {

// Encoded [0, 1] → linear [0, 1].
inline double decodeSrgb(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

// Linear [0, 1] → encoded [0, 1]; the input is clamped to [0, 1] first.
inline double encodeSrgb(double linear) {
    linear = std::clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

// Quantization to 8 bits by rounding to nearest, the inverse of v / 255.
inline std::uint8_t quantizeUnorm8(double value) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
}

}  // namespace rasterpipe
