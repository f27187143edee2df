// An OpenGL ES 3 context on Mesa's llvmpipe through EGL, surfaceless: no window, no GPU, no
// display server. The outside reference that the differential tests (tests/gltf/gl_reference/)
// and the benchmark comparator (bench/llvmpipe_bench.cpp) draw with.
//
// Implements: choosing llvmpipe (EGL_PLATFORM=surfaceless, LIBGL_ALWAYS_SOFTWARE,
// GALLIUM_DRIVER=llvmpipe), its rasterizer thread count (LP_NUM_THREADS), an ES 3.0 context
// made current on the calling thread, refusing any renderer that is not llvmpipe, and keeping
// Mesa's driver loaded until the process exits (so that LeakSanitizer sees Mesa's state whole:
// gles_context.cpp says why).
// Does not implement: window surfaces, more than one context per process, other drivers.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace rasterpipe::gl_reference {

// Everything that stops the reference from drawing: no EGL display, no ES 3 context, a
// shader that does not compile, an incomplete framebuffer.
class GlesError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class GlesContext {
public:
    // llvmpipeThreads: LP_NUM_THREADS, read by llvmpipe when its screen is created, so it must
    // be set before the display is initialised; absent keeps the environment's value (or
    // llvmpipe's default, one rasterizer thread per core). Throws GlesError.
    explicit GlesContext(std::optional<int> llvmpipeThreads = std::nullopt);
    ~GlesContext();
    GlesContext(const GlesContext&) = delete;
    GlesContext& operator=(const GlesContext&) = delete;

    // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    const std::string& renderer() const { return renderer_; }

private:
    void* display_ = nullptr;  // EGLDisplay
    void* context_ = nullptr;  // EGLContext
    std::string renderer_;
};

}  // namespace rasterpipe::gl_reference
