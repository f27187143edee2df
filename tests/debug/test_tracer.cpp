// The pipeline tracer against independent facts: the render it observes is unchanged, its
// numbers follow from the scene by hand-checkable formulas, and its verdicts are the ones
// the scene's geometry dictates.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <rasterpipe/debug/bitmap_font.hpp>
#include <rasterpipe/debug/pipeline_tracer.hpp>
#include <rasterpipe/debug/stage_recorder.hpp>
#include <rasterpipe/debug/trace_target.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/json_scene.hpp>

namespace rasterpipe::debug {
namespace {

const char* kScene = RASTERPIPE_SOURCE_DIR "/scenes/debug/two-triangles.json";

struct Traced {
    RenderResult result;
    PixelTrace pixel;
    TriangleTrace triangle;
};

Traced trace(const Scene& scene, TraceRequest request) {
    PipelineTracer tracer(request, "test");
    RenderOptions options;
    options.observer = &tracer;
    options.backend = &tracer;
    RenderResult result = renderScene(scene, options);
    return {std::move(result), tracer.pixelTrace(), tracer.triangleTrace()};
}

TEST(DebugPipelineTracer, LeavesTheRenderUnchanged) {
    Scene scene = loadJsonScene(kScene);
    RenderResult plain = renderScene(scene);
    for (TraceRequest request : {TraceRequest{TraceRequest::Kind::Pixel, 32, 24, 0, 0},
                                 TraceRequest{TraceRequest::Kind::Triangle, 0, 0, 1, 0}}) {
        Traced traced = trace(scene, request);
        for (int y = 0; y < scene.height; ++y)
            for (int x = 0; x < scene.width; ++x)
                for (int s = 0; s < scene.samples; ++s) {
                    ASSERT_EQ(traced.result.framebuffer.color(x, y, s), plain.framebuffer.color(x, y, s)) << x << "," << y;
                    ASSERT_EQ(traced.result.framebuffer.depth(x, y, s), plain.framebuffer.depth(x, y, s));
                }
        EXPECT_EQ(traced.result.counts.trianglesSubmitted, plain.counts.trianglesSubmitted);
        EXPECT_EQ(traced.result.counts.raster.samplesPassedDepth, plain.counts.raster.samplesPassedDepth);
    }
}

TEST(DebugPipelineTracer, PixelAtTheCentreMeetsThreeTrianglesInDrawOrder) {
    Scene scene = loadJsonScene(kScene);
    Traced t = trace(scene, {TraceRequest::Kind::Pixel, 32, 24, 0, 0});
    ASSERT_EQ(t.pixel.fragments.size(), 3u);
    EXPECT_EQ(t.pixel.unexplainedChanges, 0u);
    // Scene order: 'back' (z = −1), 'front' (z = 0.5, nearer), 'hidden behind' (z = −3).
    const char* names[3] = {"back", "front (cut by the left plane)", "hidden behind"};
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(t.pixel.journeys[t.pixel.fragments[i].journey].instanceName, names[i]);
        EXPECT_TRUE(t.pixel.fragments[i].matchesRender);
    }
    EXPECT_EQ(t.pixel.fragments[0].passedDepth, 0xfu);
    EXPECT_EQ(t.pixel.fragments[1].passedDepth, 0xfu);  // nearer than 'back'
    EXPECT_EQ(t.pixel.fragments[2].passedDepth, 0u);    // farther than what is stored
    EXPECT_EQ(t.pixel.fragments[2].verdict, "depth test failed on every covered sample: hidden");
    // The stored depth the hidden triangle lost against is the one 'front' wrote.
    EXPECT_EQ(t.pixel.fragments[2].samples[0].storedDepth, t.pixel.fragments[1].samples[0].depth);
    // The final value is what the render's framebuffer holds, and what 'front' wrote.
    EXPECT_EQ(t.pixel.finalSamples[0], t.result.framebuffer.color(32, 24, 0));
    EXPECT_EQ(t.pixel.finalSamples[0], t.pixel.fragments[1].output.color);
}

TEST(DebugPipelineTracer, DepthFollowsFromTheEyeDistanceByTheProjection) {
    // Screen depth of a plane at eye distance d, for near n and far f (OpenGL):
    // z_ndc = (f + n)/(f − n) − 2fn/((f − n) d), depth = (z_ndc + 1)/2. 'back' is at d = 5.
    Scene scene = loadJsonScene(kScene);
    Traced t = trace(scene, {TraceRequest::Kind::Pixel, 32, 24, 0, 0});
    const double n = 1, f = 20, d = 5;
    double expected = ((f + n) / (f - n) - 2 * f * n / ((f - n) * d) + 1) / 2;
    // float depth buffer: within one float step of the exact value.
    EXPECT_NEAR(t.pixel.fragments[0].samples[0].depth, expected, 1e-7);
}

TEST(DebugPipelineTracer, ClippedVerticesLieOnTheirPlaneAndAreBlendsOfTheInput) {
    Scene scene = loadJsonScene(kScene);
    Traced t = trace(scene, {TraceRequest::Kind::Triangle, 0, 0, 1, 0});
    const TriangleJourney& j = t.triangle.journey;
    EXPECT_EQ(j.vertices[0].outcode, 1u << kPlaneLeft);  // v0 at x = −4.5 is left of the frustum
    EXPECT_EQ(j.clipped.planesCut, 1u << kPlaneLeft);
    ASSERT_EQ(j.clipped.count, 4);
    int created = 0;
    for (int i = 0; i < j.clipped.count; ++i) {
        const ClippedVertex& v = j.clipped.vertices[static_cast<std::size_t>(i)];
        Vec4d blend = j.vertices[0].clip.position * v.weights.x + j.vertices[1].clip.position * v.weights.y +
                      j.vertices[2].clip.position * v.weights.z;
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(blend[static_cast<std::size_t>(c)], v.vertex.position[static_cast<std::size_t>(c)], 1e-12);
        EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z, 1.0, 1e-12);
        if (v.createdByPlane == kPlaneLeft) {
            ++created;
            EXPECT_NEAR(planeDistance(v.vertex.position, kPlaneLeft), 0.0, 1e-12);  // on x = −w
        }
    }
    EXPECT_EQ(created, 2);
    ASSERT_EQ(j.pieces.size(), 2u);  // a quadrilateral is fanned into two triangles
}

TEST(DebugPipelineTracer, BarycentricsReproduceThePixelCentre) {
    Scene scene = loadJsonScene(kScene);
    Traced t = trace(scene, {TraceRequest::Kind::Pixel, 32, 24, 0, 0});
    const TracedFragment& f = t.pixel.fragments[0];
    const ScreenTriangle& s = t.pixel.journeys[f.journey].pieces[static_cast<std::size_t>(f.piece)].triangle;
    Vec2d p = s.vertices[0].position * f.centreLambdaScreen.x + s.vertices[1].position * f.centreLambdaScreen.y +
              s.vertices[2].position * f.centreLambdaScreen.z;
    // Vertices are snapped to 1/256 pixel before the edge functions: half a step of error.
    EXPECT_NEAR(p.x, 32.5, 1.0 / 256);
    EXPECT_NEAR(p.y, 24.5, 1.0 / 256);
    // 'back' is parallel to the image plane, so w is constant: perspective-correct and
    // screen barycentrics agree.
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(f.centreLambdaOriginal[i], f.centreLambdaScreen[i], 1e-12);
}

TEST(DebugPipelineTracer, CulledTriangleIsReportedAtThePixelItWouldCover) {
    Scene scene = loadJsonScene(kScene);
    Traced t = trace(scene, {TraceRequest::Kind::Pixel, 42, 17, 0, 0});
    bool found = false;
    for (const TracedFragment& f : t.pixel.fragments) {
        if (t.pixel.journeys[f.journey].instanceName != "back-facing") continue;
        found = true;
        EXPECT_EQ(f.verdict, "culled: back-facing (the material is not double-sided)");
    }
    EXPECT_TRUE(found);
}

TEST(DebugPipelineTracer, TriangleCountsAgreeWithTheRender) {
    Scene scene = loadJsonScene(kScene);
    // 'front' is the nearest triangle: everything it covers passes and stays visible.
    Traced front = trace(scene, {TraceRequest::Kind::Triangle, 0, 0, 1, 0});
    EXPECT_GT(front.triangle.pixelsCovered, 0u);
    EXPECT_EQ(front.triangle.pixelsWritten, front.triangle.pixelsCovered);
    EXPECT_EQ(front.triangle.pixelsVisibleAtEnd, front.triangle.pixelsCovered);
    EXPECT_TRUE(front.triangle.matchesRender);
    // Pixels are counted once even where the two fan pieces meet.
    std::set<std::pair<int, int>> unique;
    for (const TracedPixelVisit& p : front.triangle.pixels) unique.insert({p.x, p.y});
    EXPECT_EQ(unique.size(), front.triangle.pixelsCovered);
    // Every sample written by any triangle is counted by the render; the traced one's share is
    // what its own visits say.
    std::uint64_t samples = 0;
    for (const TracedPixelVisit& p : front.triangle.pixels) samples += static_cast<std::uint64_t>(std::popcount(p.passedDepth));
    EXPECT_EQ(samples, front.triangle.samplesPassedDepth);

    // 'hidden behind' lies entirely behind 'back' (z = −3 against −1, and smaller on screen).
    Traced hidden = trace(scene, {TraceRequest::Kind::Triangle, 0, 0, 2, 0});
    EXPECT_GT(hidden.triangle.pixelsCovered, 0u);
    EXPECT_EQ(hidden.triangle.pixelsPassedDepth, 0u);
    EXPECT_EQ(hidden.triangle.pixelsWritten, 0u);

    Traced culled = trace(scene, {TraceRequest::Kind::Triangle, 0, 0, 3, 0});
    EXPECT_EQ(culled.triangle.fate, "culled: back-facing (the material is not double-sided)");
    EXPECT_EQ(culled.triangle.pixelsCovered, 0u);
}

TEST(DebugTriangleSelection, NamesIndicesAndErrors) {
    Scene scene = loadJsonScene(kScene);
    TriangleSelection byName = parseTriangleSelection("--triangle", "front (cut by the left plane):0:0", scene);
    EXPECT_EQ(byName.instanceIndex, 1u);
    TriangleSelection byIndex = parseTriangleSelection("--triangle", "2:0:0", scene);
    EXPECT_EQ(byIndex.instanceIndex, 2u);
    EXPECT_THROW(parseTriangleSelection("--triangle", "back:1:0", scene), InputError);  // one primitive only
    EXPECT_THROW(parseTriangleSelection("--triangle", "back:0:1", scene), InputError);  // one triangle only
    EXPECT_THROW(parseTriangleSelection("--triangle", "9:0:0", scene), InputError);
    EXPECT_THROW(parseTriangleSelection("--triangle", "back", scene), InputError);
    EXPECT_THROW(parsePixelSelection("--pixel", "64,0", scene), InputError);  // the image is 64 wide
    EXPECT_THROW(parsePixelSelection("--pixel", "3x4", scene), InputError);
    PixelSelection pixel = parsePixelSelection("--pixel", "63,47", scene);
    EXPECT_EQ(pixel.x, 63);
    EXPECT_EQ(pixel.y, 47);
}

TEST(DebugTriangleSelection, NameWithColonsAndRepeatedNamesAsPrimitives) {
    Scene scene;
    scene.instances.resize(3);
    for (MeshInstance& instance : scene.instances) {
        auto mesh = std::make_shared<ObjectSpaceMesh>();
        mesh->indices = {0, 1, 2};
        mesh->vertices.resize(3);
        instance.mesh = mesh;
    }
    scene.instances[0].name = "a:b";
    scene.instances[1].name = "mesh";  // a glTF mesh with two primitives gives two instances
    scene.instances[2].name = "mesh";
    EXPECT_EQ(parseTriangleSelection("--triangle", "a:b:0:0", scene).instanceIndex, 0u);
    EXPECT_EQ(parseTriangleSelection("--triangle", "mesh:1:0", scene).instanceIndex, 2u);
    EXPECT_EQ(parseTriangleSelection("--triangle", "1:1:0", scene).instanceIndex, 2u);
    EXPECT_THROW(parseTriangleSelection("--triangle", "2:1:0", scene), InputError);
}

TEST(DebugBitmapFont, GlyphsAreTheDrawnBitmaps) {
    // 'T': the top row full, then the middle column.
    std::array<std::uint8_t, kGlyphHeight> t = glyphRows('T');
    EXPECT_EQ(t[0], 0b11111);
    for (int r = 1; r < kGlyphHeight; ++r) EXPECT_EQ(t[static_cast<std::size_t>(r)], 0b00100);
    EXPECT_EQ(glyphRows('a'), glyphRows('A'));
    EXPECT_EQ(textWidth("AB"), 2 * kGlyphAdvance - 1);
    Srgb8Image image{8, 9, 3, std::vector<std::uint8_t>(8 * 9 * 3, 0)};
    drawText(image, 0, 0, "I", {255, 255, 255});
    // 'I' row 0 is .###.: lit at columns 1..3, not at 0.
    EXPECT_EQ(image.bytes[(0 * 8 + 0) * 3], 0);
    EXPECT_EQ(image.bytes[(0 * 8 + 1) * 3], 255);
    EXPECT_EQ(image.bytes[(0 * 8 + 3) * 3], 255);
}

TEST(DebugStageRecorder, RecordsEveryTriangleOnce) {
    Scene scene = loadJsonScene(kScene);
    StageRecorder recorder;
    RenderOptions options;
    options.observer = &recorder;
    RenderResult result = renderScene(scene, options);
    std::size_t triangles = 0, culled = 0;
    for (const RecordedInstance& instance : recorder.recording().instances) {
        triangles += instance.triangles.size();
        for (const RecordedTriangle& t : instance.triangles)
            for (const RecordedPiece& p : t.pieces) culled += p.culled;
    }
    EXPECT_EQ(triangles, result.counts.trianglesSubmitted);
    EXPECT_EQ(culled, result.counts.piecesCulled());
}

}  // namespace
}  // namespace rasterpipe::debug
