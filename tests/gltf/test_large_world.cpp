// Large-world precision (the notes' "miles-to-inches exceeds single precision"): the same
// scene 1e7 units from the world origin renders as it does at the origin when world
// transforms and eye-space positions are computed in double, and visibly jitters when world
// positions are rounded to float (--precision float).
#include <string>

#include <gtest/gtest.h>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/pipeline/render.hpp>

namespace rasterpipe {
namespace {

Scene load(const char* name) {
    Scene s = loadGltfScene(std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/gltf/" + name);
    s.width = 160;
    s.height = 120;
    return s;
}

// The share of pixels whose 8-bit sRGB value differs in any channel by more than one step.
double differingPercent(const Scene& a, const Scene& b, Precision precision) {
    RenderOptions options;
    options.precision = precision;
    Srgb8Image x = encodeToSrgb8(renderScene(a, options).framebuffer.resolve(), false);
    Srgb8Image y = encodeToSrgb8(renderScene(b, options).framebuffer.resolve(), false);
    std::size_t differing = 0, pixels = static_cast<std::size_t>(x.width) * x.height;
    for (std::size_t p = 0; p < pixels; ++p) {
        for (int c = 0; c < 3; ++c) {
            if (std::abs(x.bytes[p * 3 + c] - y.bytes[p * 3 + c]) > 1) {
                ++differing;
                break;
            }
        }
    }
    return 100.0 * static_cast<double>(differing) / static_cast<double>(pixels);
}

TEST(LargeWorld, FarFromTheOriginRendersTheSamePictureInDouble) {
    double percent = differingPercent(load("large_world_origin.gltf"), load("large_world_far.gltf"), Precision::Double);
    std::cout << "large world, double: " << percent << " % of pixels differ\n";
    // The criterion: at most 0.1 % of pixels differ.
    EXPECT_LE(percent, 0.1);
}

TEST(LargeWorld, FloatModeShowsTheJitter) {
    double percent = differingPercent(load("large_world_origin.gltf"), load("large_world_far.gltf"), Precision::Float);
    std::cout << "large world, float: " << percent << " % of pixels differ\n";
    // At 1e7 a float's step is 1 unit, as large as the objects: the picture must break up.
    // 5 % is far below what float rounding does here and far above what double does.
    EXPECT_GT(percent, 5.0);
}

TEST(LargeWorld, FloatModeIsHarmlessAtTheOrigin) {
    // The float mode itself is not broken: at the origin it matches double within 0.1 %.
    Scene origin = load("large_world_origin.gltf");
    RenderOptions f;
    f.precision = Precision::Float;
    Srgb8Image x = encodeToSrgb8(renderScene(origin).framebuffer.resolve(), false);
    Srgb8Image y = encodeToSrgb8(renderScene(origin, f).framebuffer.resolve(), false);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < x.bytes.size(); i += 3)
        if (x.bytes[i] != y.bytes[i] || x.bytes[i + 1] != y.bytes[i + 1] || x.bytes[i + 2] != y.bytes[i + 2]) ++differing;
    EXPECT_LE(100.0 * differing / (x.bytes.size() / 3), 0.1);
}

}  // namespace
}  // namespace rasterpipe
