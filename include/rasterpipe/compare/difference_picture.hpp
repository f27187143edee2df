// The difference picture of `rasterpipe compare --diff`: where the images differ, at a glance.
// Every pixel starts as the expected image's luminance dimmed to kDimming (a grey context of
// the scene); a pixel whose largest channel difference e is non-zero is painted with
// OpenImageIO's "turbo" colour map, from its blue (kHeatLow) for the smallest differences to
// its red (kHeatHigh) for the worst, linearly in e / maxError (the map's linear values
// sRGB-encoded, since the picture holds display values); fully opaque where e is
// over the fail threshold, blended half over the grey where it is not. A white square frames
// the worst pixel, so that a single changed pixel is found at a glance in a large picture.
// Identical images give a plain grey picture.
//
// Not here: writing the file (image_output.hpp) or the three-panel picture (side_by_side.hpp).
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <rasterpipe/compare/thresholds.hpp>

namespace rasterpipe::compare {

inline constexpr float kDimming = 0.3f;                // share of the expected luminance kept
inline constexpr float kBelowThresholdOpacity = 0.5f;  // heat opacity for differences under `fail`
inline constexpr float kHeatLow = 0.15f;   // turbo's blue, not its near-black start
inline constexpr float kHeatHigh = 0.90f;  // turbo's bright red, not its dark-red end
inline constexpr int kHeatLevels = 256;    // steps of the colour ramp (an 8-bit picture shows no more)
inline constexpr int kMarkerMinimumRadius = 3;  // pixels between the worst pixel and its frame
inline constexpr int kMarkerRadiusDivisor = 32;  // the frame grows with the picture: min(w, h) / 32

// Both images comparable (requireComparable). A 3-channel float image.
OIIO::ImageBuf makeDifferencePicture(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                                     const Thresholds& thresholds);

}  // namespace rasterpipe::compare
