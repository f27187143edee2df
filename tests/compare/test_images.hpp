// Test images built in code with OpenImageIO, and a scratch directory per test.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace rasterpipe::compare::testing {

// A float image whose channel c at (x, y) is value(x, y, c).
inline OIIO::ImageBuf makeImage(int width, int height, int channels,
                                const std::function<float(int, int, int)>& value) {
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
    if (channels == 4) spec.alpha_channel = 3;
    OIIO::ImageBuf image(spec);
    std::vector<float> pixels(static_cast<std::size_t>(width) * height * channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c)
                pixels[(static_cast<std::size_t>(y) * width + x) * channels + c] = value(x, y, c);
    image.set_pixels(image.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
    return image;
}

// An 8-bit value as the comparison sees it.
inline float byteValue(int v) { return static_cast<float>(v) / 255.0f; }

// A deterministic RGB test picture of 8-bit values: stripes, a gradient and a square.
inline OIIO::ImageBuf makePicture(int width, int height) {
    return makeImage(width, height, 3, [](int x, int y, int c) {
        int v = 40 + (x * 3 + y * 2 + c * 30) % 150 + ((x / 8 + y / 8) % 2) * 40;
        if (x > 20 && x < 40 && y > 10 && y < 30) v = 230 - c * 20;
        return byteValue(v);
    });
}

inline void writeImage(const std::filesystem::path& path, const OIIO::ImageBuf& image,
                       OIIO::TypeDesc type = OIIO::TypeDesc::UINT8) {
    std::filesystem::create_directories(path.parent_path());
    if (!image.write(path.string(), type)) throw std::runtime_error("cannot write " + path.string());
}

// A fresh, empty directory under the build tree named after the running test.
inline std::filesystem::path scratchDirectory(const std::string& name) {
    std::filesystem::path dir = std::filesystem::path(RASTERPIPE_BINARY_DIR) / "tests" / "compare-scratch" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace rasterpipe::compare::testing
