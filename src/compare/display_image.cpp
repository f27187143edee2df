#include <rasterpipe/compare/display_image.hpp>

#include <vector>

#include "pixel_access.hpp"

namespace rasterpipe::compare {

OIIO::ImageBuf displayRGB(const OIIO::ImageBuf& image) {
    const OIIO::ImageSpec& spec = image.spec();
    const int alpha = spec.alpha_channel;
    std::vector<int> colour;
    for (int c = 0; c < spec.nchannels && colour.size() < 3; ++c) {
        if (c != alpha) colour.push_back(c);
    }
    detail::FloatPixels source(image);
    const float* in = source.data();
    OIIO::ImageBuf result = detail::makeFloatImage(spec.width, spec.height, 3);
    float* out = detail::writablePixels(result);
    for (int y = 0; y < spec.height; ++y) {
        for (int x = 0; x < spec.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * spec.width + x;
            const float* p = &in[i * spec.nchannels];
            float rgb[3] = {0.0f, 0.0f, 0.0f};
            for (int k = 0; k < 3; ++k) {
                if (colour.size() >= 3) rgb[k] = p[colour[k]];
                else if (!colour.empty()) rgb[k] = p[colour[0]];
            }
            if (alpha >= 0) {
                bool light = ((x / kCheckerSquarePixels) + (y / kCheckerSquarePixels)) % 2 == 0;
                float background = light ? kCheckerLight : kCheckerDark;
                float a = p[alpha];
                for (float& v : rgb) v = v * a + background * (1.0f - a);
            }
            for (int k = 0; k < 3; ++k) out[i * 3 + k] = rgb[k];
        }
    }
    return result;
}

}  // namespace rasterpipe::compare
