// An optional observer of renderScene (render.hpp): it is told what every geometry stage
// produced, in the order the renderer produced it, so that the debugger (debug/) reports
// what the real render did instead of re-computing it.
//
// Implements: callbacks for the frame, each instance, its vertex stages (world, eye, clip
// meshes), each triangle after clipping and after the divide and viewport map, each screen
// triangle with its facing and whether it was culled, and each line and point after
// clipping. RenderOptions::observer is null by default; the renderer then only pays one
// pointer test per instance and per primitive.
// Does not implement: per-pixel callbacks. Rasterization is observed through the
// RasterBackend seam instead (debug/tracing_backend.hpp wraps the reference back end), so
// the reference back end's inner loop stays exactly as it is.
#pragma once

#include <cstddef>
#include <cstdint>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/pipeline/back_face_cull.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/pipeline/world_to_eye.hpp>

namespace rasterpipe {

struct Scene;
struct MeshInstance;

class PipelineObserver {
public:
    virtual ~PipelineObserver() = default;

    // Once, after the framebuffer is cleared and before the first instance.
    virtual void onFrameBegin(const Scene&, const Mat4d& /*worldToEye*/, const Mat4d& /*eyeToClip*/,
                              const Viewport&) {}
    // For every instance in draw order (opaque first, then blended back to front);
    // `instanceIndex` is its index in Scene::instances.
    virtual void onInstanceBegin(std::size_t /*instanceIndex*/, const MeshInstance&) {}
    // Stages 1–3 of the current instance. The meshes live only during the call.
    virtual void onVertexStages(const WorldSpaceMesh&, const EyeSpaceMesh&, const ClipSpaceMesh&) {}
    // Stage 4 for triangle `triangleIndex` of the current instance's mesh (every triangle,
    // trivially rejected or not).
    virtual void onTriangleClipped(std::uint32_t /*triangleIndex*/, const ClipSpaceTriangle&, const ClippedPolygon&) {}
    // Stages 5 and 6, for triangles with something left after clipping.
    virtual void onTriangleProjected(std::uint32_t /*triangleIndex*/, const NdcPolygon&, const ScreenPolygon&) {}
    // Each fan piece (v0, v[piece+1], v[piece+2]) of the screen polygon after facing
    // classification; the pieces not culled reach RasterBackend::drawTriangles in this order.
    virtual void onScreenTriangle(int /*pieceIndex*/, const ScreenTriangle&, Facing, bool /*culled*/) {}
    // Lines and points of the current instance; the visible ones reach the back end in order.
    virtual void onLineClipped(std::uint32_t /*lineIndex*/, const ClipSpaceLine&, const ClippedLine&) {}
    virtual void onPointTested(std::uint32_t /*pointIndex*/, const ClipSpaceVertex&, bool /*inside*/) {}
    // After the back end has drawn the current instance.
    virtual void onInstanceEnd(std::size_t /*instanceIndex*/) {}
    // Once, with the finished framebuffer.
    virtual void onFrameEnd(const Framebuffer&) {}
};

}  // namespace rasterpipe
