#include "triangle_stages.hpp"

#include <rasterpipe/pipeline/back_face_cull.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/finite_guard.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>

namespace rasterpipe {

void runTriangleStages(std::uint32_t primitiveIndex, const ClipSpaceTriangle& triangle, bool mirrored,
                       const Viewport& viewport, bool doubleSided, std::vector<ScreenTriangle>& out,
                       PipelineCounts& counts, PipelineObserver* observer, TriangleStagesScratch& scratch) {
    if (!isFiniteVertex(triangle.vertices[0]) || !isFiniteVertex(triangle.vertices[1]) || !isFiniteVertex(triangle.vertices[2])) {
        ++counts.primitivesNonFinite;  // finite_guard.hpp: never clipped, never rasterized
        return;
    }
    ClippedPolygon clipped = clipToFrustum(triangle);
    if (observer) observer->onTriangleClipped(primitiveIndex, triangle, clipped);
    if (clipped.triviallyRejected) ++counts.trianglesTriviallyRejected;
    if (clipped.triviallyAccepted) ++counts.trianglesTriviallyAccepted;
    if (clipped.planesCut) ++counts.trianglesClipped;
    if (clipped.count == 0) {
        if (!clipped.triviallyRejected) ++counts.trianglesClippedAway;
        return;
    }
    NdcPolygon ndc = divideByW(clipped);
    ScreenPolygon screen = mapNdcToScreen(ndc, viewport);
    for (int k = 0; k < screen.count; ++k) {
        if (!isFiniteScreenVertex(screen.vertices[static_cast<std::size_t>(k)])) {
            ++counts.primitivesNonFinite;
            return;
        }
    }
    if (observer) observer->onTriangleProjected(primitiveIndex, ndc, screen);
    std::array<ScreenTriangle, kMaxPolygonTriangles>& pieces = scratch.pieces;
    int n = triangulatePolygon(screen, pieces);
    counts.fanPieces += static_cast<std::uint64_t>(n);
    Vec3f faceNormal = eyeSpaceFaceNormal(triangle, mirrored);
    for (int k = 0; k < n; ++k) {
        ScreenTriangle& t = pieces[static_cast<std::size_t>(k)];
        t.mirrored = mirrored;
        t.faceNormal = faceNormal;
        t.primitiveIndex = primitiveIndex;
        t.planesCut = clipped.planesCut;
        Facing facing = classifyFacing(t);
        t.frontFacing = facing == Facing::Front;
        bool culled = cullBackFace(facing, doubleSided);
        if (observer) observer->onScreenTriangle(k, t, facing, culled);
        if (culled) {
            ++(facing == Facing::Degenerate ? counts.piecesDegenerate : counts.piecesBackFacing);
            continue;
        }
        out.push_back(t);
    }
}

}  // namespace rasterpipe
