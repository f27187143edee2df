// Benchmarks of the display pipeline. Numbers here are for comparing variants measured in
// the same run (e.g. 1 vs 4 vs 16 samples, clipped vs unclipped); machines are noisy, so
// quote ratios, not absolute times.
#include <benchmark/benchmark.h>

#include <random>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/raster/raster_backend.hpp>
#include <rasterpipe/scene/json_scene.hpp>

#ifndef RASTERPIPE_SOURCE_DIR
#define RASTERPIPE_SOURCE_DIR "."
#endif

using namespace rasterpipe;

namespace {

class FlatShader final : public FragmentShader {
public:
    VaryingMask varyingsRead() const override { return 0; }
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override {
        for (int lane = 0; lane < batch.laneCount(); ++lane) out.setColor(lane, {1, 0.5f, 0.25f, 1});
    }
};

std::vector<ScreenTriangle> randomTriangles(int count, int size, double edge) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> position(edge, size - edge), offset(-edge, edge);
    std::vector<ScreenTriangle> out;
    while (static_cast<int>(out.size()) < count) {
        double x = position(random), y = position(random);
        ScreenTriangle t;
        for (auto& v : t.vertices) {
            v.position = {x + offset(random), y + offset(random)};
            v.depth = 0.5;
        }
        out.push_back(t);
    }
    return out;
}

// Fill rate of the reference back end: 1000 random triangles of about edge² / 2 pixels.
void BM_ReferenceRasterizer(benchmark::State& state) {
    const int samples = static_cast<int>(state.range(0));
    const double edge = static_cast<double>(state.range(1));
    auto triangles = randomTriangles(1000, 512, edge);
    Framebuffer target(512, 512, samples);
    FlatShader shader;
    DrawState draw;
    draw.shader = &shader;
    auto backend = makeReferenceBackend();
    std::uint64_t shaded = 0;
    for (auto _ : state) {
        target.clear({0, 0, 0, 1});
        shaded += backend->drawTriangles(triangles, draw, target).fragmentsShaded;
    }
    state.counters["fragments/s"] = benchmark::Counter(static_cast<double>(shaded), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceRasterizer)->ArgsProduct({{1, 4, 16}, {4, 32}})->Unit(benchmark::kMillisecond);

// Clipping cost: triangles entirely inside (trivial accept) vs crossing two planes.
void BM_ClipToFrustum(benchmark::State& state) {
    const bool crossing = state.range(0) != 0;
    ClipSpaceTriangle t;
    t.vertices[0].position = {0, 0, 0, 1};
    t.vertices[1].position = crossing ? Vec4d{3, 0.5, 0, 1} : Vec4d{0.5, 0.1, 0, 1};
    t.vertices[2].position = crossing ? Vec4d{0.5, 3, 0, 1} : Vec4d{0.1, 0.5, 0, 1};
    for (auto _ : state) benchmark::DoNotOptimize(clipToFrustum(t));
}
BENCHMARK(BM_ClipToFrustum)->Arg(0)->Arg(1);

// The showcase scene, end to end (without PNG encoding).
void BM_RenderShowcase(benchmark::State& state) {
    Scene scene = loadJsonScene(std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/showcase.json");
    scene.samples = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(renderScene(scene).counts.screenTrianglesDrawn);
}
BENCHMARK(BM_RenderShowcase)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

// A mipmapped floor to the horizon at 640×480, one sample, by texture LOD rule (0 pixel,
// 1 quad, 2 llvmpipe): what the quad rules' third texcoord interpolation per pixel costs.
void BM_RenderTexturedFloor(benchmark::State& state) {
    Scene scene = loadGltfScene(std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/gltf/perspective_floor.gltf", {});
    scene.width = 640;
    scene.height = 480;
    scene.samples = 1;
    RenderOptions options;
    options.textureLod = static_cast<TextureLodRule>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(renderScene(scene, options).counts.screenTrianglesDrawn);
}
BENCHMARK(BM_RenderTexturedFloor)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
