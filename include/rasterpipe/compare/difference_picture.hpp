// The difference picture of `rasterpipe compare --diff`: where the images differ, at a glance.
// Every pixel starts as the expected image's luminance dimmed to kDimming (a grey context of
// the scene); a pixel whose largest channel difference e is non-zero is painted with
// OpenImageIO's "turbo" colour map at e / maxError (blue: small, red: the worst pixel), fully
// opaque where e is over the fail threshold, blended half over the grey where it is not. So
// failing pixels stand out, sub-threshold noise stays visible, and identical images give a
// plain grey picture.
//
// Not here: writing the file (image_output.hpp) or the three-panel picture (side_by_side.hpp).
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <rasterpipe/compare/thresholds.hpp>

namespace rasterpipe::compare {

inline constexpr float kDimming = 0.3f;                // share of the expected luminance kept
inline constexpr float kBelowThresholdOpacity = 0.5f;  // heat opacity for differences under `fail`

// Both images comparable (requireComparable). A 3-channel float image.
OIIO::ImageBuf makeDifferencePicture(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                                     const Thresholds& thresholds);

}  // namespace rasterpipe::compare
