#include <rasterpipe/compare/ssim.hpp>

#include "pixel_access.hpp"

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

// The five local moments of eqs. (14)-(16) (weighted means of a, b, a², b², ab), by
// 'valid' separable filtering, all five in each pass so that each pass reads the images once.
struct LocalMoments {
    int width = 0, height = 0;
    std::vector<double> meanA, meanB, meanAA, meanBB, meanAB;
};

LocalMoments localMoments(const LuminanceImage& a, const LuminanceImage& b, const Window& w) {
    const int width = a.width, height = a.height;
    const int outWidth = width - kSSIMWindowSize + 1;
    const int outHeight = height - kSSIMWindowSize + 1;
    const std::size_t rowsSize = static_cast<std::size_t>(outWidth) * height;
    std::vector<double> hA(rowsSize), hB(rowsSize), hAA(rowsSize), hBB(rowsSize), hAB(rowsSize);
    for (int y = 0; y < height; ++y) {
        const double* rowA = &a.values[static_cast<std::size_t>(y) * width];
        const double* rowB = &b.values[static_cast<std::size_t>(y) * width];
        for (int x = 0; x < outWidth; ++x) {
            double sA = 0, sB = 0, sAA = 0, sBB = 0, sAB = 0;
            for (int i = 0; i < kSSIMWindowSize; ++i) {
                const double va = rowA[x + i], vb = rowB[x + i], wi = w[i];
                sA += wi * va;
                sB += wi * vb;
                sAA += wi * (va * va);
                sBB += wi * (vb * vb);
                sAB += wi * (va * vb);  // products before weights: SSIM(a, b) == SSIM(b, a) and SSIM(a, a) == 1 exactly
            }
            const std::size_t at = static_cast<std::size_t>(y) * outWidth + x;
            hA[at] = sA, hB[at] = sB, hAA[at] = sAA, hBB[at] = sBB, hAB[at] = sAB;
        }
    }
    LocalMoments m;
    m.width = outWidth;
    m.height = outHeight;
    const std::size_t outSize = static_cast<std::size_t>(outWidth) * outHeight;
    m.meanA.assign(outSize, 0.0), m.meanB.assign(outSize, 0.0), m.meanAA.assign(outSize, 0.0);
    m.meanBB.assign(outSize, 0.0), m.meanAB.assign(outSize, 0.0);
    for (int y = 0; y < outHeight; ++y) {
        const std::size_t outRow = static_cast<std::size_t>(y) * outWidth;
        for (int i = 0; i < kSSIMWindowSize; ++i) {
            const double wi = w[i];
            const std::size_t inRow = static_cast<std::size_t>(y + i) * outWidth;
            for (int x = 0; x < outWidth; ++x) {
                m.meanA[outRow + x] += wi * hA[inRow + x];
                m.meanB[outRow + x] += wi * hB[inRow + x];
                m.meanAA[outRow + x] += wi * hAA[inRow + x];
                m.meanBB[outRow + x] += wi * hBB[inRow + x];
                m.meanAB[outRow + x] += wi * hAB[inRow + x];
            }
        }
    }
    return m;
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
    detail::FloatPixels source(image);
    const float* pixels = source.data();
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
    LocalMoments m = localMoments(a, b, w);
    LuminanceImage map{m.width, m.height, std::vector<double>(m.meanA.size())};
    for (std::size_t i = 0; i < map.values.size(); ++i) {
        double ma = m.meanA[i], mb = m.meanB[i];
        double varA = m.meanAA[i] - ma * ma;
        double varB = m.meanBB[i] - mb * mb;
        double cov = m.meanAB[i] - ma * mb;
        // Eq. (13).
        map.values[i] = ((2.0 * (ma * mb) + c1) * (2.0 * cov + c2)) / ((ma * ma + mb * mb + c1) * (varA + varB + c2));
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
