// gl_reference: draws an unlit scene with OpenGL ES 3 on Mesa's llvmpipe (EGL surfaceless,
// no window, no GPU) for the differential test against `rasterpipe render --samples 1`.
//
//   gl_reference SCENE.gltf -o OUT.png --width W --height H [--camera N|NAME] [--background #RRGGBB]
//
// The drawing is gl_reference/gles_scene_renderer.hpp's, which says what is shared with
// rasterpipe on purpose (the glTF loader, the draw order) and what is not (everything the test
// is about). Colour goes into an RGBA32F framebuffer from RGBA32F textures, so that neither
// 8-bit rounding nor llvmpipe's sRGB encoder is part of the comparison; the final linear →
// sRGB encoding is rasterpipe's (exact) for both pictures.
// GL's diamond-exit rule for lines is not rasterpipe's nearest-centre line rule, but the two
// pick the same pixels except at ties (a line through the exact corner between pixels).
// Does not implement: lit materials (every material is drawn unlit).
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/image/color.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/io/input_error.hpp>

#include "gles_context.hpp"
#include "gles_scene_renderer.hpp"

namespace {

[[noreturn]] void die(const std::string& message) {
    std::cerr << "gl_reference: " << message << "\n";
    std::exit(3);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace rasterpipe;
    std::string scenePath, outputPath;
    GltfLoadOptions options;
    int width = 160, height = 120;
    std::optional<Vec4f> background;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) die(a + " expects a value");
            return argv[++i];
        };
        if (a == "-o") outputPath = value();
        else if (a == "--width") width = std::stoi(value());
        else if (a == "--height") height = std::stoi(value());
        else if (a == "--camera") options.camera = value();
        else if (a == "--background") background = parseHexColor(value());
        else scenePath = a;
    }
    if (scenePath.empty() || outputPath.empty()) die("usage: gl_reference SCENE -o OUT.png [--width W] [--height H] [--camera C]");
    Scene scene;
    try {
        scene = loadGltfScene(scenePath, options);
    } catch (const InputError& error) {
        std::cerr << "gl_reference: " << error.what() << "\n";
        return 2;
    }
    if (background) scene.background = srgbToLinear(*background);
    try {
        gl_reference::GlesContext context;
        std::cerr << "gl_reference: GL_RENDERER = " << context.renderer() << "\n";
        gl_reference::SceneRenderer renderer(scene, width, height, gl_reference::ColorFormat::Float);
        renderer.drawFrame();
        writeSrgb8Image(outputPath, encodeToSrgb8(renderer.readImage(), false));
    } catch (const gl_reference::GlesError& error) {
        die(error.what());
    }
    return 0;
}
