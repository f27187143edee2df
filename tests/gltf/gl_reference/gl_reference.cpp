// gl_reference: draws an unlit scene with OpenGL ES 3 on Mesa's llvmpipe (EGL surfaceless,
// no window, no GPU) for the differential test against `rasterpipe render --samples 1`.
//
//   gl_reference SCENE.gltf -o OUT.png --width W --height H [--camera N|NAME] [--background #RRGGBB]
//
// What is shared with rasterpipe, on purpose: the glTF loader (so both draw the same
// triangles, textures and camera) and the final linear → sRGB encoding (both exact). What
// is not: everything the test is about. Eye-space positions (computed in double, as
// rasterpipe does, then narrowed to float) are projected, clipped, rasterized with GL's
// pixel-centre and top-left rules, perspective-correctly interpolated, textured (sampler
// wrap and filters, mip selection by GL's own derivatives, our mip chain uploaded as RGBA32F
// levels), depth-tested, blended and culled by llvmpipe. Colour goes into an RGBA32F
// framebuffer so that llvmpipe's sRGB encoder is not part of the comparison.
// Lines and points are drawn too (width and size 1); GL's diamond-exit rule for lines is not
// rasterpipe's nearest-centre line rule, but the two pick the same pixels except at ties
// (a line through the exact corner between pixels).
// Does not implement: lit materials (every material is drawn unlit).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/image/color.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/transforms.hpp>

namespace {

using namespace rasterpipe;

const char* const kVertexShader = R"(#version 300 es
layout(location = 0) in vec3 eyePosition;
layout(location = 1) in vec4 color;
layout(location = 2) in vec2 texcoord0;
layout(location = 3) in vec2 texcoord1;
uniform mat4 eyeToClip;
out vec4 vColor;
out vec2 vTexcoord0;
out vec2 vTexcoord1;
void main() {
    vColor = color;
    vTexcoord0 = texcoord0;
    vTexcoord1 = texcoord1;
    gl_Position = eyeToClip * vec4(eyePosition, 1.0);
    gl_PointSize = 1.0;
}
)";

const char* const kFragmentShader = R"(#version 300 es
precision highp float;
in vec4 vColor;
in vec2 vTexcoord0;
in vec2 vTexcoord1;
uniform vec4 baseColorFactor;
uniform bool hasTexture;
uniform int texcoordSet;
uniform mat3 uvTransform;
uniform sampler2D baseColorTexture;
uniform int alphaMode;  // 0 opaque, 1 mask, 2 blend
uniform float alphaCutoff;
out vec4 fragColor;
void main() {
    vec4 c = baseColorFactor * vColor;
    if (hasTexture) {
        vec2 uv = (uvTransform * vec3(texcoordSet == 1 ? vTexcoord1 : vTexcoord0, 1.0)).xy;
        c *= texture(baseColorTexture, uv);
    }
    if (alphaMode == 1 && c.a < alphaCutoff) discard;
    fragColor = vec4(c.rgb, alphaMode == 2 ? c.a : 1.0);
}
)";

[[noreturn]] void die(const std::string& message) {
    std::cerr << "gl_reference: " << message << "\n";
    std::exit(3);
}

GLuint compile(GLenum kind, const char* source) {
    GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        die(std::string("shader: ") + log);
    }
    return s;
}

GLint glWrap(TextureWrap w) {
    switch (w) {
        case TextureWrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
        case TextureWrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
        default: return GL_REPEAT;
    }
}

GLint glFilter(TextureFilter f) {
    switch (f) {
        case TextureFilter::Nearest: return GL_NEAREST;
        case TextureFilter::Linear: return GL_LINEAR;
        case TextureFilter::NearestMipmapNearest: return GL_NEAREST_MIPMAP_NEAREST;
        case TextureFilter::LinearMipmapNearest: return GL_LINEAR_MIPMAP_NEAREST;
        case TextureFilter::NearestMipmapLinear: return GL_NEAREST_MIPMAP_LINEAR;
        default: return GL_LINEAR_MIPMAP_LINEAR;
    }
}

// KHR_texture_transform as a 3×3 matrix (column-major for GL): T · R · S.
std::array<float, 9> uvMatrix(const TextureTransform& t) {
    if (!t.present) return {1, 0, 0, 0, 1, 0, 0, 0, 1};
    float c = std::cos(t.rotation), s = std::sin(t.rotation);
    // Row-major [c·sx, s·sy, ox; −s·sx, c·sy, oy; 0 0 1].
    return {c * t.scale.x, -s * t.scale.x, 0, s * t.scale.y, c * t.scale.y, 0, t.offset.x, t.offset.y, 1};
}

void setUpContext() {
    // Software rendering with llvmpipe, without a window system.
    setenv("EGL_PLATFORM", "surfaceless", 1);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    EGLDisplay display = getPlatformDisplay ? getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                                            : eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) die("no EGL display");
    if (!eglBindAPI(EGL_OPENGL_ES_API)) die("no OpenGL ES API");
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count == 0) {
        const EGLint anyConfig[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_NONE};
        if (!eglChooseConfig(display, anyConfig, &config, 1, &count) || count == 0) die("no ES 3 EGL config");
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT) die("cannot create an ES 3 context");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) die("cannot make the context current");
    std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::cerr << "gl_reference: GL_RENDERER = " << renderer << "\n";
    if (renderer.find("llvmpipe") == std::string::npos) die("the renderer is not llvmpipe: " + renderer);
}

}  // namespace

int main(int argc, char** argv) {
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
    setUpContext();

    GLuint colorBuffer, depthBuffer, framebuffer;
    glGenRenderbuffers(1, &colorBuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    glGenRenderbuffers(1, &depthBuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) die("RGBA32F framebuffer incomplete (EXT_color_buffer_float?)");
    glViewport(0, 0, width, height);
    glClearColor(scene.background.x, scene.background.y, scene.background.z, scene.background.w);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glLinkProgram(program);
    glUseProgram(program);

    const Mat4d worldToEye = scene.camera.worldToEye();
    // Drawn the way a GL program draws, in GL's window coordinates (row 0 at the bottom), and
    // the rows flipped on read-back. Not by flipping y in clip space instead: that would turn
    // GL's fill-rule ties (an edge exactly through pixel centres) and its 2×2 quads upside
    // down relative to the picture, which a GL program does not see.
    Mat4d eyeToClip = scene.camera.projection(static_cast<double>(width) / height);
    float projection[16];
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) projection[c * 4 + r] = static_cast<float>(eyeToClip.m[r][c]);
    glUniformMatrix4fv(glGetUniformLocation(program, "eyeToClip"), 1, GL_FALSE, projection);

    // The draw order of renderScene: opaque and masked in scene order, then blended far → near.
    std::vector<const MeshInstance*> order;
    std::vector<std::pair<double, const MeshInstance*>> blended;
    for (const MeshInstance& instance : scene.instances) {
        if (instance.material.alphaMode != AlphaMode::Blend) {
            order.push_back(&instance);
            continue;
        }
        Vec3d lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
        for (const auto& v : instance.mesh->vertices)
            for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v.position[a]), hi[a] = std::max(hi[a], v.position[a]);
        blended.emplace_back(transformPoint(worldToEye * instance.modelToWorld, (lo + hi) * 0.5).z, &instance);
    }
    std::stable_sort(blended.begin(), blended.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& b : blended) order.push_back(b.second);

    std::map<const Texture*, GLuint> textures;
    for (const MeshInstance* instance : order) {
        const ObjectSpaceMesh& mesh = *instance->mesh;
        const Material& m = instance->material;
        const Mat4d modelToEye = worldToEye * instance->modelToWorld;
        std::vector<float> vertices;
        for (const auto& v : mesh.vertices) {
            Vec3d e = transformPoint(worldToEye, transformPoint(instance->modelToWorld, v.position));
            vertices.insert(vertices.end(), {static_cast<float>(e.x), static_cast<float>(e.y), static_cast<float>(e.z),
                                             v.color.x, v.color.y, v.color.z, v.color.w, v.texcoord.x, v.texcoord.y,
                                             v.texcoord1.x, v.texcoord1.y});
        }
        GLuint vbo, ibo, vao;
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        glGenBuffers(1, &vbo);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
        const GLsizei stride = 11 * sizeof(float);
        const int sizes[4] = {3, 4, 2, 2}, offsets[4] = {0, 3, 7, 9};
        for (int a = 0; a < 4; ++a) {
            glEnableVertexAttribArray(a);
            glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsets[a] * sizeof(float)));
        }
        glGenBuffers(1, &ibo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * 4), mesh.indices.data(), GL_STATIC_DRAW);

        glUniform4f(glGetUniformLocation(program, "baseColorFactor"), m.baseColorFactor.x, m.baseColorFactor.y,
                    m.baseColorFactor.z, m.baseColorFactor.w);
        glUniform1i(glGetUniformLocation(program, "alphaMode"), static_cast<int>(m.alphaMode));
        glUniform1f(glGetUniformLocation(program, "alphaCutoff"), m.alphaCutoff);
        glUniform1i(glGetUniformLocation(program, "hasTexture"), m.baseColorTexture ? 1 : 0);
        if (m.baseColorTexture) {
            const Texture* t = m.baseColorTexture.texture.get();
            GLuint name;
            glGenTextures(1, &name);
            glBindTexture(GL_TEXTURE_2D, name);
            for (std::size_t level = 0; level < t->levels.size(); ++level) {
                const TextureLevel& l = t->levels[level];
                glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), GL_RGBA32F, l.width, l.height, 0, GL_RGBA, GL_FLOAT,
                             l.texels.data());
            }
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(t->levels.size()) - 1);
            const TextureSampler& s = m.baseColorTexture.sampler;
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(s.wrapS));
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(s.wrapT));
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, glFilter(s.magFilter));
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glFilter(s.minFilter));
            glUniform1i(glGetUniformLocation(program, "baseColorTexture"), 0);
            glUniform1i(glGetUniformLocation(program, "texcoordSet"), m.baseColorTexture.texcoordSet);
            auto uv = uvMatrix(m.baseColorTexture.transform);
            glUniformMatrix3fv(glGetUniformLocation(program, "uvTransform"), 1, GL_FALSE, uv.data());
        }
        if (m.alphaMode == AlphaMode::Blend) {
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        } else {
            glDisable(GL_BLEND);
            glDepthMask(GL_TRUE);
        }
        if (m.doubleSided || mesh.topology != Topology::Triangles) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
        // A negative-determinant model TM mirrors the triangles (glTF 2.0 §3.7.4).
        bool mirrored = modelToEye.upperLeft3x3().determinant() < 0;
        glFrontFace(mirrored ? GL_CW : GL_CCW);
        const GLenum mode = mesh.topology == Topology::Triangles ? GL_TRIANGLES
                            : mesh.topology == Topology::Lines ? GL_LINES
                                                               : GL_POINTS;
        glDrawElements(mode, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
    }
    glFinish();
    LinearImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * height);
    std::vector<float> rgba(image.pixels.size() * 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    // GL's row 0 is the bottom of the picture.
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::size_t from = (static_cast<std::size_t>(height - 1 - y) * width + x) * 4;
            image.pixels[static_cast<std::size_t>(y) * width + x] = {rgba[from], rgba[from + 1], rgba[from + 2], rgba[from + 3]};
        }
    }
    writeSrgb8Image(outputPath, encodeToSrgb8(image, false));
    return 0;
}
