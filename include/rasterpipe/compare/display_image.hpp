// Turning any compared image into an RGB picture a person can look at: grey is repeated into
// R, G and B, and an image with alpha is composited (straight alpha, "over") onto a grey
// checkerboard so transparent parts read as transparent.
//
// Not here: anything numeric; comparisons use the stored values (image_comparison.hpp).
#pragma once

#include <OpenImageIO/imagebuf.h>

namespace rasterpipe::compare {

inline constexpr int kCheckerSquarePixels = 8;
inline constexpr float kCheckerDark = 0.40f;
inline constexpr float kCheckerLight = 0.60f;

// A 3-channel float image of the same size, origin (0, 0).
OIIO::ImageBuf displayRGB(const OIIO::ImageBuf& image);

}  // namespace rasterpipe::compare
