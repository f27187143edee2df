// The picture of `rasterpipe compare --side-by-side`: expected | actual | difference, left to
// right, on one row, separated by kGutterPixels of dark grey. Expected and actual are shown
// with displayRGB (alpha over a checkerboard); the difference is makeDifferencePicture's.
//
// Not here: labels (there is no font); docs/compare.md states the order.
#pragma once

#include <OpenImageIO/imagebuf.h>

namespace rasterpipe::compare {

inline constexpr int kGutterPixels = 4;
inline constexpr float kGutterGrey = 0.15f;

// All three of the same size. A 3-channel float image 3 w + 2 kGutterPixels wide.
OIIO::ImageBuf makeSideBySide(const OIIO::ImageBuf& expected, const OIIO::ImageBuf& actual,
                              const OIIO::ImageBuf& difference);

}  // namespace rasterpipe::compare
