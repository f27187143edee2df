#include <rasterpipe/raster/sample_pattern.hpp>

#include <stdexcept>

namespace rasterpipe {

namespace {
// Direct3D 11 functional specification, "Standard Multisample Quality Levels"
// (D3D11_STANDARD_MULTISAMPLE_PATTERN).
constexpr std::array<SampleOffset, 1> kPattern1{{{0, 0}}};
constexpr std::array<SampleOffset, 2> kPattern2{{{4, 4}, {-4, -4}}};
constexpr std::array<SampleOffset, 4> kPattern4{{{-2, -6}, {6, -2}, {-6, 2}, {2, 6}}};
constexpr std::array<SampleOffset, 8> kPattern8{
    {{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}}};
constexpr std::array<SampleOffset, 16> kPattern16{{{1, 1}, {-1, -3}, {-3, 2}, {4, -1}, {-5, -2}, {2, 5}, {5, 3},
                                                   {3, -5}, {-2, 6}, {0, -7}, {-4, -6}, {-6, 4}, {-8, 0}, {7, -4},
                                                   {6, 7}, {-7, -8}}};
}  // namespace

bool isSupportedSampleCount(int samples) {
    return samples == 1 || samples == 2 || samples == 4 || samples == 8 || samples == 16;
}

std::span<const SampleOffset> samplePattern(int samples) {
    switch (samples) {
        case 1: return kPattern1;
        case 2: return kPattern2;
        case 4: return kPattern4;
        case 8: return kPattern8;
        case 16: return kPattern16;
        default: throw std::invalid_argument("unsupported sample count");
    }
}

}  // namespace rasterpipe
