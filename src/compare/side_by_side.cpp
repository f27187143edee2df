#include <rasterpipe/compare/side_by_side.hpp>

#include <OpenImageIO/imagebufalgo.h>

#include <rasterpipe/compare/display_image.hpp>

namespace rasterpipe::compare {

OIIO::ImageBuf makeSideBySide(const OIIO::ImageBuf& expected, const OIIO::ImageBuf& actual,
                              const OIIO::ImageBuf& difference) {
    const int width = expected.spec().width;
    const int height = expected.spec().height;
    OIIO::ImageBuf result(OIIO::ImageSpec(3 * width + 2 * kGutterPixels, height, 3, OIIO::TypeDesc::FLOAT));
    const float gutter[3] = {kGutterGrey, kGutterGrey, kGutterGrey};
    OIIO::ImageBufAlgo::fill(result, gutter);
    const OIIO::ImageBuf panels[3] = {displayRGB(expected), displayRGB(actual), displayRGB(difference)};
    for (int i = 0; i < 3; ++i) {
        const int left = i * (width + kGutterPixels);
        OIIO::ImageBufAlgo::paste(result, left, 0, 0, 0, panels[i]);
    }
    return result;
}

}  // namespace rasterpipe::compare
