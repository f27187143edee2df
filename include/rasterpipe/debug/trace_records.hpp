// The stage records of the pipeline debugger: plain structs holding what the renderer
// produced for one traced pixel or one traced triangle, stage by stage. The tracer
// (pipeline_tracer.hpp) fills them from the real render; trace_format.hpp prints them as
// text or JSON; tools/gdb/rasterpipe_printers.py prints them in gdb.
//
// Implements: the journey of a triangle (object → world → eye → clip with outcodes →
// clipped polygon → NDC → screen → fan pieces with their setup), the visit of one screen
// triangle to the traced pixel (edge functions, barycentrics, per-sample depth test against
// the stored value, shader input and output, the samples before and after), and the final
// pixel value.
// Does not implement: any computation; every number here was observed during a render.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/back_face_cull.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/mesh.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/object_to_world.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>
#include <rasterpipe/pipeline/world_to_eye.hpp>
#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

namespace rasterpipe::debug {

// The frame every record belongs to.
struct TraceFrame {
    std::string scene;  // the scene file
    int width = 0, height = 0, samplesPerPixel = 1;
    bool withAlpha = false;  // the PNG would carry alpha (background alpha < 1)
    Vec4f background;        // linear light
    Mat4d worldToEye, eyeToClip;
};

// One input vertex of a traced triangle through stages 1–3.
struct TracedVertex {
    std::uint32_t meshIndex = 0;  // index into the mesh's vertex array
    ObjectSpaceVertex object;
    WorldSpaceVertex world;
    EyeSpaceVertex eye;
    ClipSpaceVertex clip;
    std::uint8_t outcode = 0;  // bit i: outside plane i (eye_to_clip.hpp)
    std::array<double, kFrustumPlaneCount> planeDistances{};
};

// One fan piece (v0, v[k+1], v[k+2]) of the screen polygon, as the rasterizer got it.
struct TracedPiece {
    int pieceIndex = 0;
    std::array<int, 3> polygonVertices{};  // indices into the screen polygon
    ScreenTriangle triangle;
    Facing facing = Facing::Front;
    bool culled = false;
    TriangleSetup setup;  // setupTriangle(triangle), as the reference back end computes it
    // Filled when the whole triangle is traced (--triangle).
    std::uint64_t pixelsCovered = 0, pixelsPassedDepth = 0, pixelsWritten = 0;
    std::uint64_t samplesCovered = 0, samplesPassedDepth = 0, fragmentsDiscarded = 0;
};

// A triangle from the object-space mesh to its screen pieces.
struct TriangleJourney {
    std::size_t instanceIndex = 0;
    std::string instanceName;
    std::uint32_t triangleIndex = 0;  // in the instance's mesh
    Mat4d modelToWorld;
    bool mirrored = false, doubleSided = false;
    std::string shader;  // "lambert" or "unlit"
    std::array<TracedVertex, 3> vertices;
    ClippedPolygon clipped;
    bool projected = false;  // something was left after clipping, so ndc and screen are set
    NdcPolygon ndc;
    ScreenPolygon screen;
    Vec3f faceNormal;  // eye space
    std::vector<TracedPiece> pieces;
};

// One sample of the traced pixel against one screen triangle.
struct TracedSample {
    int index = 0;
    SampleOffset offset{0, 0};  // 1/16 pixel from the centre
    FixedPoint2 position;       // subpixel units
    std::array<std::int64_t, 3> edgeValues{};  // setup.edges[i].evaluate(position)
    bool covered = false;
    Vec3d lambda;  // setup order
    float depth = 0;
    float storedDepth = 1;  // in the depth buffer before this triangle
    bool passedDepth = false;
};

// One screen triangle at the traced pixel, in draw order.
struct TracedFragment {
    std::size_t journey = 0;  // index into PixelTrace::journeys
    int piece = 0;            // index into that journey's pieces
    FixedPoint2 centre;
    std::array<std::int64_t, 3> centreEdgeValues{};  // setup order
    Vec3d centreLambda;          // setup order; of the unsnapped vertices (attributeBarycentricsAt)
    Vec3d centreLambdaScreen;    // per vertex of the screen triangle (piece) as submitted
    Vec3d centreLambdaOriginal;  // perspective-correct, per vertex of the input triangle
    std::vector<TracedSample> samples;
    std::uint32_t coverage = 0, passedDepth = 0;
    bool depthTest = true, depthWrite = true, blended = false;
    bool shaded = false;
    FragmentInput input;
    FragmentOutput output;
    std::string verdict;  // one line: culled, depth-rejected, discarded, written
    std::vector<Vec4f> colorBefore, colorAfter;
    std::vector<float> depthBefore, depthAfter;
    // True when the framebuffer after the draw holds exactly what this record predicts
    // (writeSamples applied to the samples before): the trace agrees with the render.
    bool matchesRender = true;
};

// A line or point that changed the traced pixel (lines and points are traced by their
// effect only: a depth-rejected line fragment leaves no record).
struct TracedPrimitiveWrite {
    std::size_t instanceIndex = 0;
    std::string instanceName;
    std::string kind;  // "line" or "point"
    std::uint32_t index = 0;
    std::vector<Vec4f> colorBefore, colorAfter;
    std::vector<float> depthBefore, depthAfter;
};

struct PixelTrace {
    TraceFrame frame;
    int x = 0, y = 0;
    std::vector<TriangleJourney> journeys;
    std::vector<TracedFragment> fragments;  // draw order
    std::vector<TracedPrimitiveWrite> otherWrites;
    // Draws the tracer did not expect to touch the pixel that changed it anyway (a tracer
    // bug if ever non-zero; the formatter says so loudly).
    std::uint64_t unexplainedChanges = 0;
    std::vector<Vec4f> finalSamples;
    std::vector<float> finalDepths;
    Vec4f finalLinear;                  // the resolved pixel
    // After --exposure and --tone-mapping (image/tone_mapping.hpp), when either is set
    // (toneMapped false: the sRGB8 value encodes finalLinear itself).
    bool toneMapped = false;
    std::string toneMapping;            // the tone mapper's name
    double exposureEv = 0;
    Vec4f finalToneMapped;
    std::array<std::uint8_t, 4> finalSrgb8{};  // what the PNG holds (alpha only when frame.withAlpha)
};

// One pixel the traced triangle covered.
struct TracedPixelVisit {
    int x = 0, y = 0;
    int piece = 0;
    std::uint32_t coverage = 0, passedDepth = 0;
    bool shaded = false, discarded = false, written = false;
    bool visibleAtEnd = false;  // its samples still hold what this triangle wrote
    std::vector<Vec4f> colorAfter;
    std::vector<float> depthAfter;
};

struct TriangleTrace {
    TraceFrame frame;
    bool drawn = false;  // its instance was drawn at all (has a mesh)
    TriangleJourney journey;
    std::string fate;    // where it stopped, or "reached the framebuffer"
    std::vector<TracedPixelVisit> pixels;
    std::uint64_t pixelsCovered = 0, pixelsPassedDepth = 0, pixelsWritten = 0, pixelsVisibleAtEnd = 0;
    std::uint64_t samplesCovered = 0, samplesPassedDepth = 0, fragmentsDiscarded = 0;
    bool matchesRender = true;  // every visited pixel after the draw holds what the record predicts
};

}  // namespace rasterpipe::debug
