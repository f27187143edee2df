#include "fused_front_end.hpp"

#include <stdexcept>
#include <type_traits>

#include <rasterpipe/image/huge_page_allocator.hpp>
#include <rasterpipe/parallel/parallel_for.hpp>
#include <rasterpipe/pipeline/back_face_cull.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/eye_to_clip.hpp>
#include <rasterpipe/pipeline/finite_guard.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>

namespace rasterpipe {

static_assert(std::is_trivially_copyable_v<FrontEndVertex> && std::is_trivially_destructible_v<FrontEndVertex>,
              "FrontEndVertex lives in uninitialised storage");

FusedFrontEnd::~FusedFrontEnd() {
    if (vertices_) HugePageAllocator<FrontEndVertex>().deallocate(vertices_, capacity_);
}

void FusedFrontEnd::reserveVertices(std::size_t count) {
    if (count <= capacity_) return;
    if (vertices_) HugePageAllocator<FrontEndVertex>().deallocate(vertices_, capacity_);
    vertices_ = nullptr;
    capacity_ = 0;
    vertices_ = HugePageAllocator<FrontEndVertex>().allocate(count);
    capacity_ = count;
}

void FusedFrontEnd::transformVertices(const ObjectSpaceMesh& mesh, const ObjectToWorldTransform& toWorld,
                                      const WorldToEyeTransform& toEye, const Mat4d& eyeToClip,
                                      const Mat4d& toScreen) {
    reserveVertices(mesh.vertices.size());
    count_ = mesh.vertices.size();
    mirrored_ = toWorld.mirrored;
    FrontEndVertex* const records = vertices_;
    parallelForRange(mesh.vertices.size(), kVerticesPerTask, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const ClipSpaceVertex clip =
                projectVertexToClip(transformVertexToEye(transformVertexToWorld(mesh.vertices[i], toWorld), toEye), eyeToClip);
            FrontEndVertex& record = records[i];
            record.clipPosition = clip.position;
            record.outcode = 0;
            record.flags = 0;
            if (isFiniteVertex(clip) && isRepresentableClipPosition(clip.position)) {
                record.flags = kVertexClippable;
                record.outcode = computeOutcode(clip.position);
                if (record.outcode == 0 && clip.position.w >= kMinVisibleClipW) {
                    record.screen = mapNdcVertexToScreen(divideVertexByW(clip), toScreen);
                    if (isFiniteScreenVertex(record.screen)) record.flags |= kVertexInside;
                    continue;
                }
            }
            record.screen.varyings = clip.varyings;
        }
    });
}

void FusedFrontEnd::assembleTriangles(const ObjectSpaceMesh& mesh, const Viewport& viewport, bool doubleSided,
                                      std::vector<ScreenTriangle>& out, PipelineCounts& counts) {
    const FrontEndVertex* const records = vertices_;
    const std::size_t vertexCount = count_;
    const bool mirrored = mirrored_;
    const std::uint32_t* const indices = mesh.indices.data();
    auto perTriangle = [&](std::size_t i, std::vector<ScreenTriangle>& pieceOut, PipelineCounts& pieceCounts,
                           TriangleStagesScratch& scratch) {
        ++pieceCounts.trianglesSubmitted;
        const std::uint32_t i0 = indices[3 * i], i1 = indices[3 * i + 1], i2 = indices[3 * i + 2];
        if (i0 >= vertexCount || i1 >= vertexCount || i2 >= vertexCount)  // as assembleClipSpaceTriangle
            throw std::out_of_range("triangle index beyond the vertex count");
        const FrontEndVertex& a = records[i0];
        const FrontEndVertex& b = records[i1];
        const FrontEndVertex& c = records[i2];
        const auto primitiveIndex = static_cast<std::uint32_t>(i);
        if (a.flags & b.flags & c.flags & kVertexInside) {
            // What clipToFrustum trivially accepts, divideByW and mapNdcToScreen keep, and
            // triangulatePolygon passes on as its one piece.
            ++pieceCounts.trianglesTriviallyAccepted;
            ++pieceCounts.fanPieces;
            const Facing facing = classifyFacing(a.screen.position, b.screen.position, c.screen.position, mirrored);
            if (cullBackFace(facing, doubleSided)) {
                ++(facing == Facing::Degenerate ? pieceCounts.piecesDegenerate : pieceCounts.piecesBackFacing);
                return;
            }
            ScreenTriangle& t = pieceOut.emplace_back();
            t.vertices = {a.screen, b.screen, c.screen};
            t.faceNormal = eyeSpaceFaceNormal(a.screen.varyings, b.screen.varyings, c.screen.varyings, mirrored);
            t.mirrored = mirrored;
            t.frontFacing = facing == Facing::Front;
            t.primitiveIndex = primitiveIndex;
            return;
        }
        if ((a.flags & b.flags & c.flags & kVertexClippable) && (a.outcode & b.outcode & c.outcode) != 0) {
            ++pieceCounts.trianglesTriviallyRejected;  // what clipToFrustum trivially rejects
            return;
        }
        ClipSpaceTriangle triangle;
        triangle.vertices[0] = {a.clipPosition, a.screen.varyings};
        triangle.vertices[1] = {b.clipPosition, b.screen.varyings};
        triangle.vertices[2] = {c.clipPosition, c.screen.varyings};
        runTriangleStages(primitiveIndex, triangle, mirrored, viewport, doubleSided, pieceOut, pieceCounts, nullptr,
                          scratch);
    };
    runTrianglesInPieces(mesh.indices.size() / 3, pieces_, out, counts, perTriangle);
}

}  // namespace rasterpipe
