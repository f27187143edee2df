#include <rasterpipe/compare/difference_picture.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>

#include <rasterpipe/compare/display_image.hpp>

#include "pixel_access.hpp"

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
    detail::FloatPixels actualPixels(actual), expectedPixels(expected);
    const float* a = actualPixels.data();
    const float* e = expectedPixels.data();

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

    // Turbo sampled once at kHeatLevels steps (sRGB-encoded), then looked up per pixel: the
    // 8-bit picture cannot show finer steps, and it keeps large pictures fast.
    OIIO::ImageBuf ramp(OIIO::ImageSpec(kHeatLevels, 1, 1, OIIO::TypeDesc::FLOAT));
    std::vector<float> rampValues(kHeatLevels);
    for (int i = 0; i < kHeatLevels; ++i) {
        rampValues[i] = kHeatLow + (kHeatHigh - kHeatLow) * static_cast<float>(i) / static_cast<float>(kHeatLevels - 1);
    }
    ramp.set_pixels(ramp.roi(), OIIO::TypeDesc::FLOAT, rampValues.data());
    OIIO::ImageBuf heat = OIIO::ImageBufAlgo::color_map(ramp, 0, "turbo");
    std::vector<float> heatRGB(static_cast<std::size_t>(kHeatLevels) * 3);
    heat.get_pixels(heat.roi(), OIIO::TypeDesc::FLOAT, heatRGB.data());
    for (float& v : heatRGB) v = encodeSRGB(v);

    OIIO::ImageBuf result = displayRGB(expected);  // then dimmed and painted in place
    float* out = detail::writablePixels(result);
    for (std::size_t i = 0; i < pixels; ++i) {
        float* p = &out[i * 3];
        float grey = kDimming * std::clamp(kLumaRed * p[0] + kLumaGreen * p[1] + kLumaBlue * p[2], 0.0f, 1.0f);
        if (difference[i] <= 0.0f) {
            p[0] = p[1] = p[2] = grey;
            continue;
        }
        float opacity = difference[i] > thresholds.fail ? 1.0f : kBelowThresholdOpacity;
        int level = static_cast<int>(std::lround(difference[i] / maxError * static_cast<float>(kHeatLevels - 1)));
        const float* colour = &heatRGB[static_cast<std::size_t>(std::clamp(level, 0, kHeatLevels - 1)) * 3];
        for (int k = 0; k < 3; ++k) p[k] = grey * (1.0f - opacity) + colour[k] * opacity;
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
    return result;
}

}  // namespace rasterpipe::compare
