// The fused front end: renderScene's stages 1–6 and culling for a triangle mesh when nobody
// steps through them (no observer, no debugger: front_end_choice.hpp).
//
// Implements: one pass over the vertices that runs stages 1–3 (transformVertexToWorld,
// transformVertexToEye, projectVertexToClip) and, for a vertex inside every frustum plane,
// stages 5–6 (divideVertexByW, mapNdcVertexToScreen) into one record per vertex, with no
// world- or eye-space mesh in between; then one pass over the triangles that trivially
// rejects a triangle whose vertices all lie outside one plane, and trivially accepts, culls
// and emits one whose vertices all lie inside, from those records. Every other triangle (one
// that must be clipped, or has a non-finite or unrepresentable vertex) goes through the named
// stages, runTriangleStages. The per-vertex functions are the named stages' own
// (object_to_world.hpp, …), so the screen triangles, their order and the counts are the
// stepwise front end's bit for bit (tests/pipeline/test_fused_front_end.cpp).
// Why: a vertex is shared by about six triangles of a closed mesh, and most triangles of a
// large mesh are trivially accepted; the stepwise front end transforms, divides and maps each
// vertex once per triangle and builds kilobyte polygons to do it, which was 60 % of a 1 M-
// triangle frame (docs/performance.md).
// Does not implement: lines and points (renderScene keeps the stepwise stages for them), an
// observer (which needs each stage's mesh and polygon).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <rasterpipe/image/huge_page_allocator.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/object_to_world.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/pipeline/world_to_eye.hpp>

#include "triangle_stages.hpp"

namespace rasterpipe {

// One vertex after stages 1–3, and 5–6 when it lies inside the frustum.
struct FrontEndVertex {
    ScreenVertex screen;  // varyings always; position, depth and 1/w when kVertexInside is set
    Vec4d clipPosition;   // stage 3's position
    std::uint8_t outcode;  // computeOutcode(clipPosition) when kVertexClippable is set
    std::uint8_t flags;    // kVertexClippable, kVertexInside
};

// Finite (isFiniteVertex) and representable (isRepresentableClipPosition): clipToFrustum
// would classify it by its outcode.
inline constexpr std::uint8_t kVertexClippable = 1;
// Also inside every plane with w ≥ kMinVisibleClipW and a finite screen image: a triangle of
// three such vertices is what clipToFrustum trivially accepts and divideByW and
// mapNdcToScreen keep.
inline constexpr std::uint8_t kVertexInside = 2;

class FusedFrontEnd {
public:
    FusedFrontEnd() = default;
    FusedFrontEnd(const FusedFrontEnd&) = delete;
    FusedFrontEnd& operator=(const FusedFrontEnd&) = delete;
    ~FusedFrontEnd();

    // Stages 1–3, 5 and 6 for every vertex of `mesh` (in parallel).
    void transformVertices(const ObjectSpaceMesh& mesh, const ObjectToWorldTransform& toWorld,
                           const WorldToEyeTransform& toEye, const Mat4d& eyeToClip, const Mat4d& toScreen);

    // Stages 4–6 and culling for every triangle of `mesh`, whose vertices transformVertices
    // has just transformed: screen triangles to `out` in triangle order, counts to `counts`.
    // Two passes over the triangles: their fates and counts, then the drawn ones written
    // straight into `out` (no per-task lists to gather: for a one-shot render of a large mesh,
    // first touching those pages cost more than the stages, docs/performance.md).
    void assembleTriangles(const ObjectSpaceMesh& mesh, const Viewport& viewport, bool doubleSided,
                           ScreenTriangleList& out, PipelineCounts& counts);

private:
    void reserveVertices(std::size_t count);

    // Uninitialised storage (every record is written before it is read), kept from instance
    // to instance of a frame; FrontEndVertex is trivially copyable and destructible.
    FrontEndVertex* vertices_ = nullptr;
    std::size_t capacity_ = 0;
    std::size_t count_ = 0;
    bool mirrored_ = false;
    // One task's share of assembleTriangles (kTrianglesPerTask triangles).
    struct FusedPiece {
        std::vector<ScreenTriangle> staged;  // pieces of its triangles that met the named stages
        PipelineCounts counts;
        std::size_t drawn = 0;   // trivially accepted triangles drawn
        std::size_t offset = 0;  // where its first triangle goes in `out`
    };
    std::vector<FusedPiece> pieces_;
    std::vector<std::uint8_t, HugePageAllocator<std::uint8_t>> fates_;  // per triangle, TriangleFate
};

}  // namespace rasterpipe
