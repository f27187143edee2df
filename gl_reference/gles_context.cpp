#include "gles_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <string_view>

namespace rasterpipe::gl_reference {

namespace {

// Keeps Mesa's DRI driver (swrast_dri.so: llvmpipe, with the libLLVM it links) loaded until the
// process exits: dlopen(RTLD_NOLOAD | RTLD_NODELETE) of the object already loaded, a handle
// never closed. Why: eglTerminate (in ~GlesContext) makes Mesa's EGL dlclose the driver while
// two blocks of 56 bytes that the driver allocated, each reachable only from the other or
// from the driver's own data, are still held. LeakSanitizer's check at exit then reported them
// as leaked, with frames it could not name (the code unmapped, they printed as
// libubsan.so+0x1eccb3, the module now nearest; against /proc/self/maps taken just before the
// dlclose they lie in swrast_dri.so's text). With the driver kept, LeakSanitizer scans Mesa's
// state as it is at exit: no report, and a leak Mesa really had would still be reported, its
// frames named (docs/reliability.md, "Sanitizers"). Costs nothing: one context per process.
void keepDriverLoadedUntilExit() {
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            std::string_view name = info->dlpi_name ? info->dlpi_name : "";
            if (name.ends_with("_dri.so")) (void)dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
}

}  // namespace

GlesContext::GlesContext(std::optional<int> llvmpipeThreads) {
    // Software rendering with llvmpipe, without a window system.
    setenv("EGL_PLATFORM", "surfaceless", 1);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    if (llvmpipeThreads) setenv("LP_NUM_THREADS", std::to_string(*llvmpipeThreads).c_str(), 1);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    EGLDisplay display = getPlatformDisplay ? getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                                            : eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) throw GlesError("no EGL display");
    display_ = display;
    if (!eglBindAPI(EGL_OPENGL_ES_API)) throw GlesError("no OpenGL ES API");
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count == 0) {
        const EGLint anyConfig[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_NONE};
        if (!eglChooseConfig(display, anyConfig, &config, 1, &count) || count == 0) throw GlesError("no ES 3 EGL config");
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT) throw GlesError("cannot create an ES 3 context");
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) throw GlesError("cannot make the context current");
    renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer_.find("llvmpipe") == std::string::npos) throw GlesError("the renderer is not llvmpipe: " + renderer_);
    keepDriverLoadedUntilExit();
}

GlesContext::~GlesContext() {
    if (!display_) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

}  // namespace rasterpipe::gl_reference
