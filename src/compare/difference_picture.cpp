#include <rasterpipe/compare/difference_picture.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>

#include <rasterpipe/compare/display_image.hpp>

namespace rasterpipe::compare {

namespace {

// Rec. 709 luma of the displayed RGB: only for the grey context, never for a number.
constexpr float kLumaRed = 0.2126f;
constexpr float kLumaGreen = 0.7152f;
constexpr float kLumaBlue = 0.0722f;

// OpenImageIO's colour maps are linear-light values; the picture holds display (sRGB-encoded)
// values, so the map is encoded with the sRGB transfer function (IEC 61966-2-1 §5.2).
float encodeSRGB(float linear) {
    linear = std::clamp(linear, 0.0f, 1.0f);
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

OIIO::ImageBuf makeDifferencePicture(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                                     const Thresholds& thresholds) {
    const OIIO::ImageSpec& spec = expected.spec();
    const int width = spec.width, height = spec.height, channels = spec.nchannels;
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    std::vector<float> a(pixels * channels), e(pixels * channels);
    actual.get_pixels(actual.roi(), OIIO::TypeDesc::FLOAT, a.data());
    expected.get_pixels(expected.roi(), OIIO::TypeDesc::FLOAT, e.data());

    // Largest channel difference per pixel, and over the image (the first worst pixel in
    // scanline order, as ImageBufAlgo::compare reports it).
    std::vector<float> difference(pixels, 0.0f);
    float maxError = 0.0f;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
        float d = 0.0f;
        for (int c = 0; c < channels; ++c) d = std::max(d, std::fabs(a[i * channels + c] - e[i * channels + c]));
        difference[i] = d;
        if (d > maxError) {
            maxError = d;
            worst = i;
        }
    }

    OIIO::ImageBuf scaled(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT));
    std::vector<float> t(pixels, 0.0f);
    if (maxError > 0.0f) {
        for (std::size_t i = 0; i < pixels; ++i) t[i] = kHeatLow + (kHeatHigh - kHeatLow) * (difference[i] / maxError);
    }
    scaled.set_pixels(scaled.roi(), OIIO::TypeDesc::FLOAT, t.data());
    OIIO::ImageBuf heat = OIIO::ImageBufAlgo::color_map(scaled, 0, "turbo");
    std::vector<float> heatRGB(pixels * 3);
    heat.get_pixels(heat.roi(), OIIO::TypeDesc::FLOAT, heatRGB.data());

    OIIO::ImageBuf context = displayRGB(expected);
    std::vector<float> out(pixels * 3);
    context.get_pixels(context.roi(), OIIO::TypeDesc::FLOAT, out.data());
    for (std::size_t i = 0; i < pixels; ++i) {
        float* p = &out[i * 3];
        float grey = kDimming * std::clamp(kLumaRed * p[0] + kLumaGreen * p[1] + kLumaBlue * p[2], 0.0f, 1.0f);
        float opacity = 0.0f;
        if (difference[i] > 0.0f) opacity = difference[i] > thresholds.fail ? 1.0f : kBelowThresholdOpacity;
        for (int k = 0; k < 3; ++k) p[k] = grey * (1.0f - opacity) + encodeSRGB(heatRGB[i * 3 + k]) * opacity;
    }
    if (maxError > 0.0f) {
        // The frame around the worst pixel: the outline of a square, clipped to the picture.
        const int radius = std::max(kMarkerMinimumRadius, std::min(width, height) / kMarkerRadiusDivisor);
        const int cx = static_cast<int>(worst % static_cast<std::size_t>(width));
        const int cy = static_cast<int>(worst / static_cast<std::size_t>(width));
        for (int y = cy - radius; y <= cy + radius; ++y) {
            for (int x = cx - radius; x <= cx + radius; ++x) {
                bool onFrame = std::abs(x - cx) == radius || std::abs(y - cy) == radius;
                if (!onFrame || x < 0 || y < 0 || x >= width || y >= height) continue;
                float* p = &out[(static_cast<std::size_t>(y) * width + x) * 3];
                p[0] = p[1] = p[2] = 1.0f;
            }
        }
    }
    OIIO::ImageBuf result(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
    result.set_pixels(result.roi(), OIIO::TypeDesc::FLOAT, out.data());
    return result;
}

}  // namespace rasterpipe::compare
