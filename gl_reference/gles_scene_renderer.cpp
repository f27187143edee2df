#include "gles_scene_renderer.hpp"

#include <GLES3/gl3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <rasterpipe/image/color.hpp>
#include <rasterpipe/math/transforms.hpp>

#include "gles_context.hpp"

namespace rasterpipe::gl_reference {

namespace {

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

// One program per material kind (textured or not, alpha mode), as a GL application would
// compile them: llvmpipe runs both sides of a branch on a uniform, so a single program with
// `if (hasTexture)` would sample a texture for every untextured fragment too, and a `discard`
// anywhere in it would cost every draw its early depth test.
const char* const kFragmentShaderBody = R"(
precision highp float;
in vec4 vColor;
in vec2 vTexcoord0;
in vec2 vTexcoord1;
uniform vec4 baseColorFactor;
uniform int texcoordSet;
uniform mat3 uvTransform;
uniform sampler2D baseColorTexture;
uniform float alphaCutoff;
out vec4 fragColor;
void main() {
    vec4 c = baseColorFactor * vColor;
#if HAS_TEXTURE
    vec2 uv = (uvTransform * vec3(texcoordSet == 1 ? vTexcoord1 : vTexcoord0, 1.0)).xy;
    c *= texture(baseColorTexture, uv);
#endif
#if ALPHA_MODE == 1
    if (c.a < alphaCutoff) discard;
#endif
    fragColor = vec4(c.rgb, ALPHA_MODE == 2 ? c.a : 1.0);
}
)";

constexpr int kAlphaModes = 3;  // AlphaMode::Opaque, Mask, Blend

// Interleaved vertex: eye position (3), colour (4), TEXCOORD_0 (2), TEXCOORD_1 (2).
constexpr int kFloatsPerVertex = 11;

GLuint compile(GLenum kind, const char* source) {
    GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw GlesError(std::string("shader: ") + log);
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

// renderScene's order: opaque and masked in scene order, then blended far → near.
std::vector<const MeshInstance*> drawOrder(const Scene& scene, const Mat4d& worldToEye) {
    std::vector<const MeshInstance*> order;
    std::vector<std::pair<double, const MeshInstance*>> blended;
    for (const MeshInstance& instance : scene.instances) {
        if (!instance.mesh) continue;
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
    return order;
}

struct Program {
    GLuint name = 0;
    GLint baseColorFactor = -1, alphaCutoff = -1, baseColorTexture = -1, texcoordSet = -1, uvTransform = -1;
};

int programIndex(bool textured, int alphaMode) { return (textured ? kAlphaModes : 0) + alphaMode; }

}  // namespace

struct SceneRenderer::Resources {
    // One draw call and the state it is drawn with.
    struct Draw {
        GLuint vertexArray = 0;
        GLsizei indexCount = 0;
        GLenum mode = GL_TRIANGLES;
        int program = 0;  // programIndex
        Vec4f baseColorFactor;
        int alphaMode = 0;
        float alphaCutoff = 0.5f;
        GLuint texture = 0;  // 0: untextured
        GLuint sampler = 0;
        int texcoordSet = 0;
        std::array<float, 9> uvTransform{};
        bool blend = false;
        bool cull = false;
        bool mirrored = false;
    };

    int width = 0, height = 0, samples = 1;
    ColorFormat format = ColorFormat::Float;
    Vec4f background;
    GLuint colorBuffer = 0, depthBuffer = 0, framebuffer = 0;
    std::array<float, 16> eyeToClip{};
    std::array<Program, 2 * kAlphaModes> programs{};  // by programIndex, compiled when first used
    std::vector<Draw> draws;
    std::vector<GLuint> buffers, vertexArrays, samplers;
    std::map<const Texture*, GLuint> textures;

    ~Resources() {
        for (auto& entry : textures) glDeleteTextures(1, &entry.second);
        if (!samplers.empty()) glDeleteSamplers(static_cast<GLsizei>(samplers.size()), samplers.data());
        if (!vertexArrays.empty()) glDeleteVertexArrays(static_cast<GLsizei>(vertexArrays.size()), vertexArrays.data());
        if (!buffers.empty()) glDeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
        glDeleteFramebuffers(1, &framebuffer);
        glDeleteRenderbuffers(1, &colorBuffer);
        glDeleteRenderbuffers(1, &depthBuffer);
        for (const Program& p : programs) glDeleteProgram(p.name);
    }

    void makeFramebuffer() {
        GLenum colorFormat = format == ColorFormat::Float ? GL_RGBA32F : format == ColorFormat::Srgb8 ? GL_SRGB8_ALPHA8 : GL_RGBA8;
        auto storage = [&](GLuint buffer, GLenum internalFormat) {
            glBindRenderbuffer(GL_RENDERBUFFER, buffer);
            if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, internalFormat, width, height);
            else glRenderbufferStorage(GL_RENDERBUFFER, internalFormat, width, height);
        };
        glGenRenderbuffers(1, &colorBuffer);
        storage(colorBuffer, colorFormat);
        glGenRenderbuffers(1, &depthBuffer);
        storage(depthBuffer, GL_DEPTH_COMPONENT32F);
        glGenFramebuffers(1, &framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            throw GlesError("framebuffer incomplete (" + std::to_string(samples) +
                            " samples; RGBA32F needs EXT_color_buffer_float)");
        }
    }

    int useProgram(bool textured, int alphaMode) {
        int index = programIndex(textured, alphaMode);
        Program& p = programs[static_cast<std::size_t>(index)];
        if (p.name) return index;
        std::string fragmentSource = "#version 300 es\n#define HAS_TEXTURE " + std::to_string(textured ? 1 : 0) +
                                     "\n#define ALPHA_MODE " + std::to_string(alphaMode) + "\n" + kFragmentShaderBody;
        p.name = glCreateProgram();
        GLuint vertex = compile(GL_VERTEX_SHADER, kVertexShader), fragment = compile(GL_FRAGMENT_SHADER, fragmentSource.c_str());
        glAttachShader(p.name, vertex);
        glAttachShader(p.name, fragment);
        glLinkProgram(p.name);
        glDeleteShader(vertex);
        glDeleteShader(fragment);
        GLint ok = 0;
        glGetProgramiv(p.name, GL_LINK_STATUS, &ok);
        if (!ok) throw GlesError("the program does not link");
        auto at = [&](const char* name) { return glGetUniformLocation(p.name, name); };
        p.baseColorFactor = at("baseColorFactor");
        p.alphaCutoff = at("alphaCutoff");
        p.baseColorTexture = at("baseColorTexture");
        p.texcoordSet = at("texcoordSet");
        p.uvTransform = at("uvTransform");
        // Uniforms live in the program object: the projection and the texture unit are set once.
        glUseProgram(p.name);
        glUniformMatrix4fv(at("eyeToClip"), 1, GL_FALSE, eyeToClip.data());
        glUniform1i(p.baseColorTexture, 0);
        return index;
    }

    // Our mip chain, level by level, so that both renderers sample the same texels.
    GLuint uploadTexture(const Texture& t) {
        auto found = textures.find(&t);
        if (found != textures.end()) return found->second;
        GLuint name;
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        for (std::size_t level = 0; level < t.levels.size(); ++level) {
            const TextureLevel& l = t.levels[level];
            if (format == ColorFormat::Float) {
                glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), GL_RGBA32F, l.width, l.height, 0, GL_RGBA, GL_FLOAT,
                             l.texels.data());
            } else {
                LinearImage image{l.width, l.height, {}};
                image.pixels.assign(l.texels.begin(), l.texels.end());
                Srgb8Image encoded = encodeToSrgb8(image, true);
                glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
                glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), GL_SRGB8_ALPHA8, l.width, l.height, 0, GL_RGBA,
                             GL_UNSIGNED_BYTE, encoded.bytes.data());
            }
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(t.levels.size()) - 1);
        textures.emplace(&t, name);
        return name;
    }

    GLuint makeSampler(const TextureSampler& s) {
        GLuint name;
        glGenSamplers(1, &name);
        glSamplerParameteri(name, GL_TEXTURE_WRAP_S, glWrap(s.wrapS));
        glSamplerParameteri(name, GL_TEXTURE_WRAP_T, glWrap(s.wrapT));
        glSamplerParameteri(name, GL_TEXTURE_MAG_FILTER, glFilter(s.magFilter));
        glSamplerParameteri(name, GL_TEXTURE_MIN_FILTER, glFilter(s.minFilter));
        samplers.push_back(name);
        return name;
    }

    void upload(const MeshInstance& instance, const Mat4d& worldToEye) {
        const ObjectSpaceMesh& mesh = *instance.mesh;
        const Material& m = instance.material;
        std::vector<float> vertices;
        vertices.reserve(mesh.vertices.size() * kFloatsPerVertex);
        for (const auto& v : mesh.vertices) {
            Vec3d e = transformPoint(worldToEye, transformPoint(instance.modelToWorld, v.position));
            vertices.insert(vertices.end(), {static_cast<float>(e.x), static_cast<float>(e.y), static_cast<float>(e.z),
                                             v.color.x, v.color.y, v.color.z, v.color.w, v.texcoord.x, v.texcoord.y,
                                             v.texcoord1.x, v.texcoord1.y});
        }
        Draw draw;
        GLuint vertexBuffer, indexBuffer;
        glGenVertexArrays(1, &draw.vertexArray);
        vertexArrays.push_back(draw.vertexArray);
        glBindVertexArray(draw.vertexArray);
        glGenBuffers(1, &vertexBuffer);
        buffers.push_back(vertexBuffer);
        glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
        const GLsizei stride = kFloatsPerVertex * sizeof(float);
        const int sizes[4] = {3, 4, 2, 2}, offsets[4] = {0, 3, 7, 9};
        for (int a = 0; a < 4; ++a) {
            glEnableVertexAttribArray(a);
            glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsets[a] * sizeof(float)));
        }
        glGenBuffers(1, &indexBuffer);
        buffers.push_back(indexBuffer);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                     mesh.indices.data(), GL_STATIC_DRAW);
        glBindVertexArray(0);

        draw.indexCount = static_cast<GLsizei>(mesh.indices.size());
        draw.mode = mesh.topology == Topology::Triangles ? GL_TRIANGLES : mesh.topology == Topology::Lines ? GL_LINES : GL_POINTS;
        draw.baseColorFactor = m.baseColorFactor;
        draw.alphaMode = static_cast<int>(m.alphaMode);
        draw.alphaCutoff = m.alphaCutoff;
        draw.program = useProgram(static_cast<bool>(m.baseColorTexture), draw.alphaMode);
        if (m.baseColorTexture) {
            draw.texture = uploadTexture(*m.baseColorTexture.texture);
            draw.sampler = makeSampler(m.baseColorTexture.sampler);
            draw.texcoordSet = m.baseColorTexture.texcoordSet;
            draw.uvTransform = uvMatrix(m.baseColorTexture.transform);
        }
        draw.blend = m.alphaMode == AlphaMode::Blend;
        draw.cull = !m.doubleSided && mesh.topology == Topology::Triangles;
        // A negative-determinant model TM mirrors the triangles (glTF 2.0 §3.7.4).
        draw.mirrored = (worldToEye * instance.modelToWorld).upperLeft3x3().determinant() < 0;
        draws.push_back(draw);
    }

    void issue(const Draw& d) const {
        const Program& p = programs[static_cast<std::size_t>(d.program)];
        glUseProgram(p.name);
        glBindVertexArray(d.vertexArray);
        glUniform4f(p.baseColorFactor, d.baseColorFactor.x, d.baseColorFactor.y, d.baseColorFactor.z, d.baseColorFactor.w);
        if (d.alphaMode == static_cast<int>(AlphaMode::Mask)) glUniform1f(p.alphaCutoff, d.alphaCutoff);
        if (d.texture) {
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, d.texture);
            glBindSampler(0, d.sampler);
            glUniform1i(p.texcoordSet, d.texcoordSet);
            glUniformMatrix3fv(p.uvTransform, 1, GL_FALSE, d.uvTransform.data());
        }
        if (d.blend) {
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        } else {
            glDisable(GL_BLEND);
            glDepthMask(GL_TRUE);
        }
        if (d.cull) {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        } else {
            glDisable(GL_CULL_FACE);
        }
        glFrontFace(d.mirrored ? GL_CW : GL_CCW);
        glDrawElements(d.mode, d.indexCount, GL_UNSIGNED_INT, nullptr);
    }
};

SceneRenderer::SceneRenderer(const Scene& scene, int width, int height, ColorFormat format, int samples)
    : resources_(std::make_unique<Resources>()) {
    Resources& r = *resources_;
    r.width = width;
    r.height = height;
    r.samples = samples;
    r.format = format;
    r.background = scene.background;
    r.makeFramebuffer();
    // Drawn the way a GL program draws, in GL's window coordinates (row 0 at the bottom), and
    // the rows flipped on read-back. Not by flipping y in clip space instead: that would turn
    // GL's fill-rule ties (an edge exactly through pixel centres) and its 2×2 quads upside
    // down relative to the picture, which a GL program does not see.
    const Mat4d eyeToClip = scene.camera.projection(static_cast<double>(width) / height);
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) r.eyeToClip[c * 4 + row] = static_cast<float>(eyeToClip.m[row][c]);
    const Mat4d worldToEye = scene.camera.worldToEye();
    for (const MeshInstance* instance : drawOrder(scene, worldToEye)) r.upload(*instance, worldToEye);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::drawFrame() {
    const Resources& r = *resources_;
    glBindFramebuffer(GL_FRAMEBUFFER, r.framebuffer);
    glViewport(0, 0, r.width, r.height);
    // The previous frame may end with a blended draw, which turned depth writes off; glClear
    // obeys the depth mask.
    glDepthMask(GL_TRUE);
    glClearColor(r.background.x, r.background.y, r.background.z, r.background.w);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (const Resources::Draw& draw : r.draws) r.issue(draw);
}

LinearImage SceneRenderer::readImage() const {
    const Resources& r = *resources_;
    if (r.samples != 1) throw GlesError("reading back a multisampled framebuffer is not implemented");
    glBindFramebuffer(GL_FRAMEBUFFER, r.framebuffer);
    glFinish();
    LinearImage image;
    image.width = r.width;
    image.height = r.height;
    image.pixels.resize(static_cast<std::size_t>(r.width) * r.height);
    std::vector<float> rgba(image.pixels.size() * 4);
    if (r.format == ColorFormat::Float) {
        glReadPixels(0, 0, r.width, r.height, GL_RGBA, GL_FLOAT, rgba.data());
    } else {
        std::vector<std::uint8_t> bytes(rgba.size());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, r.width, r.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        for (std::size_t i = 0; i < bytes.size(); ++i) rgba[i] = bytes[i] / 255.0f;
    }
    // GL's row 0 is the bottom of the picture.
    for (int y = 0; y < r.height; ++y) {
        for (int x = 0; x < r.width; ++x) {
            std::size_t from = (static_cast<std::size_t>(r.height - 1 - y) * r.width + x) * 4;
            Vec4f pixel{rgba[from], rgba[from + 1], rgba[from + 2], rgba[from + 3]};
            image.pixels[static_cast<std::size_t>(y) * r.width + x] = r.format == ColorFormat::Srgb8 ? srgbToLinear(pixel) : pixel;
        }
    }
    return image;
}

std::uint64_t SceneRenderer::trianglesPerFrame() const {
    std::uint64_t triangles = 0;
    for (const Resources::Draw& draw : resources_->draws)
        if (draw.mode == GL_TRIANGLES) triangles += static_cast<std::uint64_t>(draw.indexCount / 3);
    return triangles;
}

}  // namespace rasterpipe::gl_reference
