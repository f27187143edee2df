#include <rasterpipe/compare/ssim.hpp>

#include <array>
#include <cassert>
#include <cmath>


namespace rasterpipe::compare {

namespace {

// Rec. 601 luma weights, as MATLAB's rgb2gray (used by the SSIM reference code).
constexpr double kLumaRed = 0.299;
constexpr double kLumaGreen = 0.587;
constexpr double kLumaBlue = 0.114;

using Window = std::array<double, kSSIMWindowSize>;

// The 1-D factor of the separable 11x11 Gaussian window: w(i) ∝ exp(-i²/2σ²), sum 1. The
// outer product of two unit-sum factors is the unit-sum 2-D window of the paper.
Window gaussianWindow() {
    Window w{};
    double sum = 0.0;
    const int half = kSSIMWindowSize / 2;
    for (int i = 0; i < kSSIMWindowSize; ++i) {
        double d = i - half;
        w[i] = std::exp(-(d * d) / (2.0 * kSSIMWindowSigma * kSSIMWindowSigma));
        sum += w[i];
    }
    for (double& v : w) v /= sum;
    return w;
}

// 'valid' separable filtering: the output is (width-10) x (height-10).
LuminanceImage filterValid(const LuminanceImage& in, const Window& w) {
    const int outWidth = in.width - kSSIMWindowSize + 1;
    const int outHeight = in.height - kSSIMWindowSize + 1;
    std::vector<double> rows(static_cast<std::size_t>(outWidth) * in.height);
    for (int y = 0; y < in.height; ++y) {
        const double* row = &in.values[static_cast<std::size_t>(y) * in.width];
        for (int x = 0; x < outWidth; ++x) {
            double s = 0.0;
            for (int i = 0; i < kSSIMWindowSize; ++i) s += w[i] * row[x + i];
            rows[static_cast<std::size_t>(y) * outWidth + x] = s;
        }
    }
    LuminanceImage out{outWidth, outHeight, std::vector<double>(static_cast<std::size_t>(outWidth) * outHeight)};
    for (int y = 0; y < outHeight; ++y) {
        for (int x = 0; x < outWidth; ++x) {
            double s = 0.0;
            for (int i = 0; i < kSSIMWindowSize; ++i) s += w[i] * rows[static_cast<std::size_t>(y + i) * outWidth + x];
            out.values[static_cast<std::size_t>(y) * outWidth + x] = s;
        }
    }
    return out;
}

LuminanceImage product(const LuminanceImage& a, const LuminanceImage& b) {
    LuminanceImage p{a.width, a.height, std::vector<double>(a.values.size())};
    for (std::size_t i = 0; i < a.values.size(); ++i) p.values[i] = a.values[i] * b.values[i];
    return p;
}

}  // namespace

LuminanceImage luminanceOf(const OIIO::ImageBuf& image) {
    const OIIO::ImageSpec& spec = image.spec();
    LuminanceImage lum{spec.width, spec.height, std::vector<double>(static_cast<std::size_t>(spec.width) * spec.height)};
    const int alpha = spec.alpha_channel;
    // Colour channels: the first three that are not alpha; fewer than three means grey.
    std::vector<int> colour;
    for (int c = 0; c < spec.nchannels && colour.size() < 3; ++c) {
        if (c != alpha) colour.push_back(c);
    }
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
    for (int y = 0; y < spec.height; ++y) {
        for (int x = 0; x < spec.width; ++x) {
            const float* pixel = &pixels[(static_cast<std::size_t>(y) * spec.width + x) * spec.nchannels];
            double value = 0.0;
            if (colour.size() >= 3) {
                value = kLumaRed * pixel[colour[0]] + kLumaGreen * pixel[colour[1]] + kLumaBlue * pixel[colour[2]];
            } else if (!colour.empty()) {
                value = pixel[colour[0]];
            }
            lum.values[static_cast<std::size_t>(y) * spec.width + x] = value;
        }
    }
    return lum;
}

LuminanceImage ssimMap(const LuminanceImage& a, const LuminanceImage& b) {
    assert(a.width == b.width && a.height == b.height);
    assert(a.width >= kSSIMWindowSize && a.height >= kSSIMWindowSize);
    const Window w = gaussianWindow();
    const double c1 = (kSSIMK1 * kSSIMDynamicRange) * (kSSIMK1 * kSSIMDynamicRange);
    const double c2 = (kSSIMK2 * kSSIMDynamicRange) * (kSSIMK2 * kSSIMDynamicRange);
    // Local statistics, eqs. (14)-(16): weighted means, variances and covariance.
    LuminanceImage muA = filterValid(a, w);
    LuminanceImage muB = filterValid(b, w);
    LuminanceImage aa = filterValid(product(a, a), w);
    LuminanceImage bb = filterValid(product(b, b), w);
    LuminanceImage ab = filterValid(product(a, b), w);
    LuminanceImage map{muA.width, muA.height, std::vector<double>(muA.values.size())};
    for (std::size_t i = 0; i < map.values.size(); ++i) {
        double ma = muA.values[i], mb = muB.values[i];
        double varA = aa.values[i] - ma * ma;
        double varB = bb.values[i] - mb * mb;
        double cov = ab.values[i] - ma * mb;
        // Eq. (13).
        map.values[i] = ((2.0 * ma * mb + c1) * (2.0 * cov + c2)) / ((ma * ma + mb * mb + c1) * (varA + varB + c2));
    }
    return map;
}

std::optional<double> meanSSIM(const LuminanceImage& a, const LuminanceImage& b) {
    if (a.width < kSSIMWindowSize || a.height < kSSIMWindowSize) return std::nullopt;
    LuminanceImage map = ssimMap(a, b);
    double sum = 0.0;
    for (double v : map.values) sum += v;
    return sum / static_cast<double>(map.values.size());
}

std::optional<double> meanSSIM(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
    return meanSSIM(luminanceOf(a), luminanceOf(b));
}

}  // namespace rasterpipe::compare
