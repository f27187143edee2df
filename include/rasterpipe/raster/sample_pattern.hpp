// Sample positions inside a pixel for anti-aliasing.
//
// Implements: the Direct3D 11 standard multisample patterns (D3D11_STANDARD_MULTISAMPLE_
// PATTERN, offsets from the pixel centre in 1/16 pixel) for 1, 2, 4, 8 and 16 samples; one
// sample sits exactly at the pixel centre, which makes --samples 1 match any conformant GL
// rasterizer.
// Does not implement: programmable or centroid sample positions.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <span>

namespace rasterpipe {

inline constexpr int kMaxSamplesPerPixel = 16;
inline constexpr int kSamplePatternUnitsPerPixel = 16;  // offsets are in 1/16 pixel

struct SampleOffset {
    std::int8_t x, y;  // from the pixel centre, in 1/16 pixel, y down
};

// The number of samples in a coverage mask. One sample per pixel is the common case, and the
// x86-64 baseline has no POPCNT instruction (std::popcount is then a library call), so it is
// answered without one.
inline int countSamples(std::uint32_t mask) { return mask <= 1u ? static_cast<int>(mask) : std::popcount(mask); }

// True for 1, 2, 4, 8 and 16.
bool isSupportedSampleCount(int samples);

// The pattern for a supported count (see isSupportedSampleCount).
std::span<const SampleOffset> samplePattern(int samples);

}  // namespace rasterpipe
