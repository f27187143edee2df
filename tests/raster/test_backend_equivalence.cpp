// The tiled back end against the reference back end on real scenes, and the tiled back end's
// determinism (issue 10, "Exactness").
//
// Equivalence: every scene of the golden-image suite (tests/golden/CMakeLists.txt and
// tests/gltf/CMakeLists.txt, with their render arguments) and the many-translucent-triangles
// scene, rendered by renderScene with each back end: every depth sample must be bit-identical
// (coverage and depth are integer edge functions and the same interpolation), and every colour
// sample too, unless the case lists a known difference — the measured worst difference and the
// reason, as docs/performance.md must list it. No case does today.
//
// Determinism: the tiled back end renders scenes/tests/translucent-overlap.json (640 × 480,
// hundreds of translucent triangles of eleven instances overlapping, blended in submission
// order; and at 4 samples) bit-identically with 1, 2, 3 and 7 threads (ThreadLimit) and from
// one run to the next.
//
// Does not check: the PNG files (the golden tests do), timing (bench/ does).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <optional>

#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "backend_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::test;

namespace {

// A colour difference a case is known to have, with why (docs/performance.md lists each).
struct KnownColourDifference {
    float worst = 0;     // the largest |tiled − reference| per channel, measured
    const char* reason = "";
};

struct SceneCase {
    const char* name;
    const char* scene;  // relative to the repository root
    int width = 0, height = 0, samples = 0;  // 0: the scene's own; a width alone keeps the aspect, as render does
    GltfLoadOptions gltf{};
    TextureLodRule textureLod = kDefaultTextureLodRule;
    Precision precision = Precision::Double;
    std::optional<KnownColourDifference> known{};
};

Scene loadCase(const SceneCase& c) {
    Scene scene = loadSceneFile(std::filesystem::path(RASTERPIPE_SOURCE_DIR) / c.scene, c.gltf);
    if (c.width && !c.height) {
        scene.height = std::max(1, static_cast<int>(std::lround(static_cast<double>(c.width) * scene.height / scene.width)));
        scene.width = c.width;
    } else if (c.width) {
        scene.width = c.width;
        scene.height = c.height;
    }
    if (c.samples) scene.samples = c.samples;
    return scene;
}

RenderResult renderCase(const Scene& scene, const SceneCase& c, RasterBackendKind backend) {
    RenderOptions options;
    options.backendKind = backend;
    options.textureLod = c.textureLod;
    options.precision = c.precision;
    return renderScene(scene, options);
}

constexpr const char* kTranslucentScene = "scenes/tests/translucent-overlap.json";

// Sizes and arguments as the golden tests render them.
const SceneCase kCases[] = {
    {.name = "showcase", .scene = "scenes/showcase.json"},
    {.name = "showcase_1spp", .scene = "scenes/showcase.json", .width = 400, .samples = 1},
    {.name = "room_clipped_by_every_plane", .scene = "scenes/foundation/room-clipped-by-every-plane.json"},
    {.name = "perspective_correct_colours", .scene = "scenes/foundation/perspective-correct-colours.json"},
    {.name = "gltf_primitive_modes", .scene = "scenes/gltf/primitive_modes.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_component_types", .scene = "scenes/gltf/component_types.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_sparse", .scene = "scenes/gltf/sparse.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_sampler_wrap", .scene = "scenes/gltf/sampler_wrap.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_sampler_filters", .scene = "scenes/gltf/sampler_filters.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_sampler_filters_large", .scene = "scenes/gltf/sampler_filters.gltf", .width = 320, .height = 240, .samples = 1},
    {.name = "gltf_alpha_modes", .scene = "scenes/gltf/alpha_modes.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_double_sided", .scene = "scenes/gltf/double_sided.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_hierarchy", .scene = "scenes/gltf/hierarchy.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_unlit", .scene = "scenes/gltf/unlit.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_unlit_glb", .scene = "scenes/gltf/unlit.glb", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_texture_transform", .scene = "scenes/gltf/texture_transform.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_external_files", .scene = "scenes/gltf/external_files.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_missing_texture", .scene = "scenes/gltf/missing_texture.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_lights", .scene = "scenes/gltf/lights.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_large_world_far", .scene = "scenes/gltf/large_world_far.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_large_world_float", .scene = "scenes/gltf/large_world_far.gltf", .width = 160, .height = 120, .samples = 1,
     .precision = Precision::Float},
    {.name = "gltf_perspective_floor", .scene = "scenes/gltf/perspective_floor.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_camera_perspective", .scene = "scenes/gltf/cameras.gltf", .width = 160, .height = 120, .samples = 1,
     .gltf = {.sceneIndex = std::nullopt, .camera = "perspective"}},
    {.name = "gltf_camera_orthographic", .scene = "scenes/gltf/cameras.gltf", .width = 160, .height = 120, .samples = 1,
     .gltf = {.sceneIndex = std::nullopt, .camera = "orthographic"}},
    {.name = "gltf_camera_infinite", .scene = "scenes/gltf/cameras.gltf", .width = 160, .height = 120, .samples = 1,
     .gltf = {.sceneIndex = std::nullopt, .camera = "2"}},
    {.name = "gltf_minification", .scene = "scenes/gltf/minification.gltf", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_minification_quad_lod", .scene = "scenes/gltf/minification.gltf", .width = 160, .height = 120, .samples = 1,
     .textureLod = TextureLodRule::PerQuad},
    {.name = "gltf_minification_pixel_lod", .scene = "scenes/gltf/minification.gltf", .width = 160, .height = 120, .samples = 1,
     .textureLod = TextureLodRule::PerPixel},
    {.name = "gltf_blender_like", .scene = "scenes/gltf/blender_like.glb", .width = 160, .height = 120, .samples = 1},
    {.name = "gltf_auto_camera", .scene = "scenes/gltf/blender_like.glb", .width = 160, .height = 120, .samples = 1,
     .gltf = {.sceneIndex = 1, .camera = std::nullopt}},
    {.name = "json_gltf_include", .scene = "scenes/gltf/gltf_include.json"},
    {.name = "json_handedness_left", .scene = "scenes/json/handedness_left.json"},
    {.name = "translucent_overlap", .scene = kTranslucentScene},
    {.name = "translucent_overlap_4_samples", .scene = kTranslucentScene, .samples = 4},
    {.name = "translucent_overlap_16_samples_small", .scene = kTranslucentScene, .width = 200, .samples = 16},
};

class BackendEquivalence : public ::testing::TestWithParam<SceneCase> {};

}  // namespace

INSTANTIATE_TEST_SUITE_P(Scenes, BackendEquivalence, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<SceneCase>& info) { return std::string(info.param.name); });

TEST_P(BackendEquivalence, TiledEqualsReferenceSampleForSample) {
    const SceneCase& c = GetParam();
    const Scene scene = loadCase(c);
    const RenderResult reference = renderCase(scene, c, RasterBackendKind::Reference);
    const RenderResult tiled = renderCase(scene, c, RasterBackendKind::Tiled);
    ASSERT_GT(reference.counts.raster.samplesPassedDepth, 0u) << "the case draws nothing: it would prove nothing";
    const FrameDifference d = compareFrames(tiled.framebuffer, reference.framebuffer);
    EXPECT_EQ(d.depthDiffering, 0u) << d.depthDiffering << " of " << d.samples
                                    << " depth samples differ (coverage and depth must be bit-identical); first at "
                                    << d.firstDepthDifference();
    if (c.known) {
        // Colours allowed to differ by at most the measured worst difference, and the test
        // says so on every run.
        std::cout << "[ known difference ] " << c.name << ": " << d.colourDiffering << " of " << d.samples
                  << " colour samples differ, worst " << d.worstColour << " (listed: " << c.known->worst << "; "
                  << c.known->reason << ")\n";
        EXPECT_LE(d.worstColour, c.known->worst) << "worse than the listed difference; first at " << d.firstColourDifference();
    } else {
        EXPECT_EQ(d.colourDiffering, 0u)
            << d.colourDiffering << " of " << d.samples << " colour samples differ, worst difference " << d.worstColour
            << "; first at " << d.firstColourDifference()
            << ". If this cannot be bit-identical, list the case in docs/performance.md with the measured worst "
               "difference and the reason, and give it a KnownColourDifference here.";
    }
    expectSameStatisticsUpToHiddenSurfaces(tiled.counts.raster, reference.counts.raster, reference.framebuffer.samplesPerPixel());
}

// Thread counts 1, 2, 3 and 7 (more than this machine's cores, and odd, so that tiles are
// shared out unevenly), each twice, all bit-identical to the first single-threaded render.
TEST(TiledBackendDeterminism, TranslucentOverlapIsBitIdenticalForAnyThreadCountAndRun) {
    for (int samples : {1, 4}) {
        SceneCase c{.name = "translucent", .scene = kTranslucentScene, .samples = samples};
        const Scene scene = loadCase(c);
        std::optional<RenderResult> first;
        for (int threads : {1, 2, 3, 7}) {
            ThreadLimit limit(threads);
            for (int run = 0; run < 2; ++run) {
                RenderResult result = renderCase(scene, c, RasterBackendKind::Tiled);
                if (!first) {
                    first = std::move(result);
                    // The scene is what the test needs: thousands of triangles, most of them
                    // blended, more than one fragment per pixel on average (measured: 2,178
                    // drawn, 490,099 fragments at 1 sample).
                    ASSERT_GT(first->counts.screenTrianglesDrawn, 2000u);
                    ASSERT_GT(first->counts.raster.fragmentsShaded, 640u * 480);
                    continue;
                }
                const FrameDifference d = compareFrames(result.framebuffer, first->framebuffer);
                EXPECT_EQ(d.colourDiffering + d.depthDiffering, 0u)
                    << samples << " samples, " << threads << " threads, run " << run + 1 << ": " << d.colourDiffering
                    << " colour and " << d.depthDiffering << " depth samples differ from the single-threaded render "
                    << "(worst colour difference " << d.worstColour << "; first at " << d.firstColourDifference() << ")";
                expectSameStatistics(result.counts.raster, first->counts.raster);
            }
        }
    }
}
