// The structural similarity index (SSIM) of Wang, Bovik, Sheikh and Simoncelli, "Image
// quality assessment: from error visibility to structural similarity", IEEE Transactions on
// Image Processing 13(4):600-612, 2004: eq. (13) evaluated in an 11x11 circular-symmetric
// Gaussian window (sigma 1.5, normalised to unit sum) at every position where the window
// fits inside the image, with C1 = (K1 L)^2, C2 = (K2 L)^2, K1 = 0.01, K2 = 0.03, L = 1 (the
// dynamic range of 0..1 values), and the mean SSIM (MSSIM, eq. (17)) over those positions.
// That is what the authors' reference code ssim_index.m computes ('valid' filtering).
//
// It is computed on luminance: one channel as is; otherwise Y = 0.299 R + 0.587 G + 0.114 B
// on the stored values, the weights of MATLAB's rgb2gray that the reference code was run
// with. Alpha is ignored.
//
// Not here: the automatic downsampling of the authors' later ssim.m, colour SSIM, MS-SSIM.
#pragma once

#include <optional>
#include <vector>

#include <OpenImageIO/imagebuf.h>

namespace rasterpipe::compare {

inline constexpr int kSSIMWindowSize = 11;      // Wang et al. 2004, §III-C
inline constexpr double kSSIMWindowSigma = 1.5;
inline constexpr double kSSIMK1 = 0.01;
inline constexpr double kSSIMK2 = 0.03;
inline constexpr double kSSIMDynamicRange = 1.0;

// A single-channel image, row-major.
struct LuminanceImage {
    int width = 0;
    int height = 0;
    std::vector<double> values;
};

LuminanceImage luminanceOf(const OIIO::ImageBuf& image);

// The SSIM map: (width - 10) x (height - 10) values, one per window position.
LuminanceImage ssimMap(const LuminanceImage& a, const LuminanceImage& b);

// Mean SSIM in [-1, 1]; 1 only for identical luminance. Absent when either side of the
// images is shorter than the window (the reference code returns -Inf there).
std::optional<double> meanSSIM(const LuminanceImage& a, const LuminanceImage& b);
std::optional<double> meanSSIM(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b);

}  // namespace rasterpipe::compare
