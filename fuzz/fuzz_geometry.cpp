// Fuzz target: the geometry stages and both rasterizer back ends fed arbitrary clip-space
// primitives — NaN, ±Inf, huge, denormal and tiny coordinates, w near 0 and negative,
// degenerate and zero-area triangles — must never crash or read out of bounds, and the
// reference and tiled back ends must produce identical framebuffers (every colour and
// depth sample bit for bit: their contract, raster_backend.hpp). A difference aborts.
//
// The input (fuzz_bytes.hpp decodes the numbers): width, height (its top bit: draw inside
// beginFrame/endFrame), samples, a flag byte (blend, double-sided, Lambert or unlit, depth
// write, mirrored, texture, LOD rule; the metallic-roughness shader is not fuzzed), then vertices of
// x, y, z, w, RGBA, normal, UV, three at a time. Each triangle goes through runTriangleStages,
// renderScene's own front end for a triangle (the finite guard, clipToFrustum, divideByW,
// mapNdcToScreen, triangulatePolygon, back-face culling);
// its first edge also goes down the line path and its last vertex down the point path.
//
// Built with libFuzzer (RASTERPIPE_BUILD_FUZZERS=ON) and as a replay driver that runs
// fuzz/corpus/geometry and fuzz/regressions/geometry under ctest (fuzz/CMakeLists.txt).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/back_face_cull.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/finite_guard.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/raster/backend_factory.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

#include "fuzz_bytes.hpp"
#include "src/pipeline/triangle_stages.hpp"
#include "shaders-cpu/lambert_shader.hpp"
#include "shaders-cpu/unlit_shader.hpp"

namespace {

using namespace rasterpipe;

constexpr int kMaxWidth = 48, kMaxHeight = 40;  // several 8×8 blocks, one 64×64 tile
constexpr std::size_t kMaxTriangles = 48;
constexpr int kSampleCounts[] = {1, 2, 4, 8, 16};

ClipSpaceVertex vertexFrom(fuzz::FuzzBytes& in) {
    ClipSpaceVertex v;
    v.position = Vec4d{in.number(), in.number(), in.number(), in.number()};
    v.varyings.setColor({in.floatNumber(), in.floatNumber(), in.floatNumber(), in.floatNumber()});
    v.varyings.setNormal({in.floatNumber(), in.floatNumber(), in.floatNumber()});
    v.varyings.setTexcoord({in.floatNumber(), in.floatNumber()});
    return v;
}

// A 4×4 texture with one mip level below it, so that sampling and LOD selection run too.
std::shared_ptr<Texture> checkerTexture() {
    auto texture = std::make_shared<Texture>();
    for (int size : {4, 2, 1}) {
        TextureLevel level;
        level.width = level.height = size;
        for (int i = 0; i < size * size; ++i) level.texels.push_back(Vec4f{float(i % 2), 0.5f, float(i % 3) / 2, 1});
        texture->levels.push_back(std::move(level));
    }
    return texture;
}

struct Primitives {
    std::vector<ScreenTriangle> triangles;
    std::vector<ScreenLine> lines;
    std::vector<ScreenVertex> points;
};

// Stages 4–6 and culling, as renderScene runs them: the triangle through runTriangleStages
// itself (the finite guard, clipToFrustum, divideByW, mapNdcToScreen, the fan, culling), the
// line and the point through the same guard and stages as render.cpp's. The guard matters:
// src/raster/ is specified for finite input only (finite_guard.hpp), and without it a NaN
// colour reached both back ends, which then differed in the NaN's bits (fuzz/regressions/
// geometry/nan-colour-reaches-the-back-ends).
void addPrimitives(const ClipSpaceTriangle& triangle, std::uint32_t index, const Viewport& viewport, bool doubleSided,
                   bool mirrored, Primitives& out) {
    PipelineCounts counts;
    TriangleStagesScratch scratch;
    runTriangleStages(index, triangle, mirrored, viewport, doubleSided, out.triangles, counts, nullptr, scratch);
    const ClipSpaceLine line{{triangle.vertices[0], triangle.vertices[1]}};
    ClippedLine clipped = isFiniteVertex(line.vertices[0]) && isFiniteVertex(line.vertices[1]) ? clipLineToFrustum(line)
                                                                                              : ClippedLine{};
    if (clipped.visible) {
        ScreenLine s;
        for (int k = 0; k < 2; ++k) {
            const Vec4d& p = clipped.vertices[k].position;
            s.vertices[k] = mapNdcVertexToScreen(NdcVertex{p.xyz() / p.w, 1.0 / p.w, clipped.vertices[k].varyings}, viewport);
        }
        if (isFiniteScreenVertex(s.vertices[0]) && isFiniteScreenVertex(s.vertices[1])) out.lines.push_back(s);
    }
    const ClipSpaceVertex& point = triangle.vertices[2];
    if (isFiniteVertex(point) && isPointInsideFrustum(point)) {
        const Vec4d& p = point.position;
        ScreenVertex screen = mapNdcVertexToScreen(NdcVertex{p.xyz() / p.w, 1.0 / p.w, point.varyings}, viewport);
        if (isFiniteScreenVertex(screen)) out.points.push_back(screen);
    }
}

// Where two framebuffers of the same size first differ, bit for bit (as identicalTo compares).
void printFirstDifference(const Framebuffer& reference, const Framebuffer& tiled) {
    for (int y = 0; y < reference.height(); ++y)
        for (int x = 0; x < reference.width(); ++x)
            for (int s = 0; s < reference.samplesPerPixel(); ++s) {
                const Vec4f& a = reference.color(x, y, s);
                const Vec4f& b = tiled.color(x, y, s);
                const float da = reference.depth(x, y, s), db = tiled.depth(x, y, s);
                if (std::memcmp(&a, &b, sizeof a) != 0 || std::memcmp(&da, &db, sizeof da) != 0) {
                    std::fprintf(stderr, "  first at pixel (%d, %d) sample %d: reference %.9g %.9g %.9g %.9g depth %.9g, "
                                 "tiled %.9g %.9g %.9g %.9g depth %.9g\n", x, y, s, a.x, a.y, a.z, a.w, da, b.x, b.y, b.z, b.w, db);
                    return;
                }
            }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // One thread: a frame this small is one tile, and on a busy machine waiting for workers
    // costs more than the work (the contract tests check every thread count).
    static const ThreadLimit oneThread(1);
    fuzz::FuzzBytes in(data, size);
    const int width = 1 + static_cast<int>(in.choice(kMaxWidth));
    const std::uint8_t heightByte = in.byte();
    const Viewport viewport{width, 1 + (heightByte & 0x7f) % kMaxHeight};
    const bool inAFrame = heightByte & 0x80;  // beginFrame … endFrame: the tiled back end holds opaque draws back
    const int samples = kSampleCounts[in.choice(std::size(kSampleCounts))];
    const std::uint8_t flags = in.byte();
    const bool blend = flags & 1, doubleSided = flags & 2, lambert = flags & 4, noDepthWrite = flags & 8,
               mirrored = flags & 16, textured = flags & 32;
    const TextureLodRule lodRule = static_cast<TextureLodRule>((flags >> 6) % 3);

    Primitives primitives;
    for (std::uint32_t i = 0; !in.empty() && i < kMaxTriangles; ++i) {
        ClipSpaceTriangle triangle{{vertexFrom(in), vertexFrom(in), vertexFrom(in)}};
        addPrimitives(triangle, i, viewport, doubleSided, mirrored, primitives);
    }

    Material material;
    material.doubleSided = doubleSided;
    material.shading = lambert ? ShadingModel::Lambert : ShadingModel::Unlit;
    if (blend) material.alphaMode = AlphaMode::Blend;
    if (textured) material.baseColorTexture.texture = checkerTexture();
    std::vector<EyeSpaceLight> lights(2);
    lights[1].kind = EyeSpaceLight::Kind::Point;
    lights[1].position = Vec3f{0, 1, -1};
    UnlitShader unlit(material);
    LambertShader lambertShader(material, lights);
    DrawState state;
    state.shader = lambert ? static_cast<const FragmentShader*>(&lambertShader) : &unlit;
    state.blend = blend ? BlendMode::AlphaOver : BlendMode::Replace;
    state.depthWrite = !noDepthWrite;
    state.textureLod = lodRule;

    std::vector<Framebuffer> framebuffers;
    for (RasterBackendKind kind : {RasterBackendKind::Reference, RasterBackendKind::Tiled}) {
        // Made cleared, in one pass: constructing and then clearing cost ~10 % of this target
        // under ASan (every Vec4f value-initialised through __asan_memset, then written again).
        Framebuffer& target = framebuffers.emplace_back(viewport.width, viewport.height, samples, Vec4f{0.1f, 0.2f, 0.3f, 1.0f});
        std::unique_ptr<RasterBackend> backend = makeRasterBackend(kind);
        if (inAFrame) backend->beginFrame(target);
        backend->drawTriangles(primitives.triangles, state, target);
        backend->drawLines(primitives.lines, state, target);
        backend->drawPoints(primitives.points, state, target);
        if (inAFrame) backend->endFrame(target);
    }
    if (!framebuffers[0].identicalTo(framebuffers[1])) {
        std::fprintf(stderr, "fuzz_geometry: the tiled back end's framebuffer differs from the reference's\n");
        printFirstDifference(framebuffers[0], framebuffers[1]);
        std::abort();
    }
    return 0;
}
