// Fuzz target: the geometry stages and both rasterizer back ends fed arbitrary clip-space
// primitives — NaN, ±Inf, huge, denormal and tiny coordinates, w near 0 and negative,
// degenerate and zero-area triangles — must never crash or read out of bounds, and the
// reference and tiled back ends must produce identical framebuffers (every colour and
// depth sample bit for bit: their contract, raster_backend.hpp). A difference aborts.
//
// The input (fuzz_bytes.hpp decodes the numbers): width, height (its top bit: draw inside
// beginFrame/endFrame), samples, a flag byte (blend, double-sided, Lambert or unlit, depth
// write, mirrored, texture, LOD rule; the metallic-roughness shader is not fuzzed), then vertices of
// x, y, z, w, RGBA, normal, UV, three at a time. Each triangle goes through clipToFrustum,
// divideByW, mapNdcToScreen, triangulatePolygon and back-face culling as renderScene does;
// its first edge also goes down the line path and its last vertex down the point path.
//
// Built with libFuzzer (RASTERPIPE_BUILD_FUZZERS=ON) and as a replay driver that runs
// fuzz/corpus/geometry and fuzz/regressions/geometry under ctest (fuzz/CMakeLists.txt).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/back_face_cull.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/raster/backend_factory.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

#include "fuzz_bytes.hpp"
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

// Stages 4–6 and culling, as renderScene's triangleStagesOf, lineStages and pointStages.
void addPrimitives(const ClipSpaceTriangle& triangle, std::uint32_t index, const Viewport& viewport, bool doubleSided,
                   bool mirrored, Primitives& out) {
    ClippedPolygon clipped = clipToFrustum(triangle);
    if (clipped.count != 0) {
        ScreenPolygon screen = mapNdcToScreen(divideByW(clipped), viewport);
        std::array<ScreenTriangle, kMaxPolygonTriangles> pieces;
        int n = triangulatePolygon(screen, pieces);
        Vec3f faceNormal = eyeSpaceFaceNormal(triangle, mirrored);
        for (int k = 0; k < n; ++k) {
            ScreenTriangle& t = pieces[static_cast<std::size_t>(k)];
            t.mirrored = mirrored;
            t.faceNormal = faceNormal;
            t.primitiveIndex = index;
            Facing facing = classifyFacing(t);
            t.frontFacing = facing == Facing::Front;
            if (!cullBackFace(facing, doubleSided)) out.triangles.push_back(t);
        }
    }
    ClippedLine line = clipLineToFrustum(ClipSpaceLine{{triangle.vertices[0], triangle.vertices[1]}});
    if (line.visible) {
        ScreenLine s;
        for (int k = 0; k < 2; ++k) {
            const Vec4d& p = line.vertices[k].position;
            s.vertices[k] = mapNdcVertexToScreen(NdcVertex{p.xyz() / p.w, 1.0 / p.w, line.vertices[k].varyings}, viewport);
        }
        out.lines.push_back(s);
    }
    const ClipSpaceVertex& point = triangle.vertices[2];
    if (isPointInsideFrustum(point)) {
        const Vec4d& p = point.position;
        out.points.push_back(mapNdcVertexToScreen(NdcVertex{p.xyz() / p.w, 1.0 / p.w, point.varyings}, viewport));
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
        std::abort();
    }
    return 0;
}
