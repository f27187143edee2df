// Drawing a rasterpipe Scene with OpenGL ES 3 (on llvmpipe, gles_context.hpp) into an
// offscreen framebuffer, the way a GL program draws it: what the differential tests compare
// `rasterpipe render` against and what the benchmark comparator times.
//
// What is shared with rasterpipe, on purpose: the loaded Scene (so both draw the same
// triangles, textures and camera, and our mip chain is uploaded level by level) and the draw
// order of renderScene (opaque and masked instances in scene order, then blended ones from
// far to near by the eye-space depth of their bounding-box centre). Eye-space positions are
// computed once, in double as rasterpipe does, then narrowed to float. What is not shared:
// everything after that. llvmpipe projects, clips, rasterizes with GL's pixel-centre and
// top-left rules, interpolates perspective-correctly, samples (sampler wrap and filters, mip
// selection by its own derivatives), depth-tests (LESS), blends and culls. Each material kind
// (textured or not; opaque, mask or blend) gets its own program, as a GL application compiles
// them, so that llvmpipe runs no texture lookup and no discard a draw does not need.
// Lines and points are drawn with width and size 1.
//
// Does not implement: lit materials (every material is drawn unlit: base colour factor ×
// COLOR_0 × base colour texture, alpha modes), emissive terms, a camera that moves after
// construction (eye-space positions are uploaded once), reading back a multisampled image.
#pragma once

#include <cstdint>
#include <memory>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::gl_reference {

// The colour buffer and the textures it is drawn with.
enum class ColorFormat {
    // RGBA32F colour buffer and RGBA32F textures: no 8-bit rounding anywhere and llvmpipe's
    // sRGB encoder not involved, for the differential tests (needs EXT_color_buffer_float).
    Float,
    // SRGB8_ALPHA8 colour buffer and textures: linear values stored sRGB-encoded in 8 bits,
    // the 8-bit sRGB image rasterpipe writes; what an application would draw into.
    Srgb8,
    // RGBA8 colour buffer (linear values stored as they are) with SRGB8_ALPHA8 textures.
    Rgba8,
};

class SceneRenderer {
public:
    // Needs a current context. Compiles the program, makes a width × height framebuffer with
    // `samples` samples per pixel and a 32-bit float depth buffer, uploads every instance's
    // eye-space vertices, indices and textures. Throws GlesError.
    SceneRenderer(const Scene& scene, int width, int height, ColorFormat format, int samples = 1);
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Clears colour and depth and issues every draw call of one frame; does not wait for
    // llvmpipe to finish it (glFinish does).
    void drawFrame();

    // Waits for the frame and reads it back as linear RGBA, row 0 at the top (8-bit sRGB
    // buffers decoded, RGBA8 taken as linear). Single-sampled buffers only (throws otherwise).
    LinearImage readImage() const;

    // Triangles submitted per frame (lines and points not counted), as rasterpipe counts them.
    std::uint64_t trianglesPerFrame() const;

private:
    struct Resources;
    std::unique_ptr<Resources> resources_;
};

}  // namespace rasterpipe::gl_reference
