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

namespace {

// What became of a triangle in the first pass of assembleTriangles.
enum TriangleFate : std::uint8_t {
    kFateNothingDrawn = 0,  // rejected, culled, clipped away or not finite
    kFateDrawnFront,        // trivially accepted and drawn, front-facing
    kFateDrawnBack,         // … back-facing (a double-sided material)
    kFateStaged,            // through the named stages: its pieces are in the task's staged list
};

}  // namespace

void FusedFrontEnd::assembleTriangles(const ObjectSpaceMesh& mesh, const Viewport& viewport, bool doubleSided,
                                      ScreenTriangleList& out, PipelineCounts& counts) {
    const FrontEndVertex* const records = vertices_;
    const std::size_t vertexCount = count_;
    const bool mirrored = mirrored_;
    const std::uint32_t* const indices = mesh.indices.data();
    const std::size_t triangleCount = mesh.indices.size() / 3;
    if (fates_.size() < triangleCount) fates_.resize(triangleCount);
    std::uint8_t* const fates = fates_.data();
    const std::size_t pieceCount = (triangleCount + kTrianglesPerTask - 1) / kTrianglesPerTask;
    if (pieces_.size() < pieceCount) pieces_.resize(pieceCount);

    // First pass: every triangle's fate and counts; the pieces of the few that need the named
    // stages into their task's list. Nothing of the many trivially accepted ones is copied yet.
    parallelForRange(pieceCount, 1, [&](std::size_t begin, std::size_t end) {
        auto scratch = std::make_unique<TriangleStagesScratch>();
        for (std::size_t p = begin; p < end; ++p) {
            FusedPiece& piece = pieces_[p];
            piece.staged.clear();
            piece.counts = {};
            piece.drawn = 0;
            PipelineCounts& pieceCounts = piece.counts;
            const std::size_t last = std::min(triangleCount, (p + 1) * kTrianglesPerTask);
            for (std::size_t i = p * kTrianglesPerTask; i < last; ++i) {
                ++pieceCounts.trianglesSubmitted;
                fates[i] = kFateNothingDrawn;
                const std::uint32_t i0 = indices[3 * i], i1 = indices[3 * i + 1], i2 = indices[3 * i + 2];
                if (i0 >= vertexCount || i1 >= vertexCount || i2 >= vertexCount)  // as assembleClipSpaceTriangle
                    throw std::out_of_range("triangle index beyond the vertex count");
                const FrontEndVertex& a = records[i0];
                const FrontEndVertex& b = records[i1];
                const FrontEndVertex& c = records[i2];
                if (a.flags & b.flags & c.flags & kVertexInside) {
                    // What clipToFrustum trivially accepts, divideByW and mapNdcToScreen keep,
                    // and triangulatePolygon passes on as its one piece.
                    ++pieceCounts.trianglesTriviallyAccepted;
                    ++pieceCounts.fanPieces;
                    const Facing facing = classifyFacing(a.screen.position, b.screen.position, c.screen.position, mirrored);
                    if (cullBackFace(facing, doubleSided)) {
                        ++(facing == Facing::Degenerate ? pieceCounts.piecesDegenerate : pieceCounts.piecesBackFacing);
                        continue;
                    }
                    fates[i] = facing == Facing::Front ? kFateDrawnFront : kFateDrawnBack;
                    ++piece.drawn;
                    continue;
                }
                if ((a.flags & b.flags & c.flags & kVertexClippable) && (a.outcode & b.outcode & c.outcode) != 0) {
                    ++pieceCounts.trianglesTriviallyRejected;  // what clipToFrustum trivially rejects
                    continue;
                }
                ClipSpaceTriangle triangle;
                triangle.vertices[0] = {a.clipPosition, a.screen.varyings};
                triangle.vertices[1] = {b.clipPosition, b.screen.varyings};
                triangle.vertices[2] = {c.clipPosition, c.screen.varyings};
                const std::size_t before = piece.staged.size();
                runTriangleStages(static_cast<std::uint32_t>(i), triangle, mirrored, viewport, doubleSided, piece.staged,
                                  pieceCounts, nullptr, *scratch);
                if (piece.staged.size() > before) fates[i] = kFateStaged;
            }
        }
    });

    // Where each task's triangles go, in triangle order.
    std::size_t total = out.size();
    for (std::size_t p = 0; p < pieceCount; ++p) {
        pieces_[p].offset = total;
        total += pieces_[p].drawn + pieces_[p].staged.size();
        counts.addFrontEnd(pieces_[p].counts);
    }
    out.resize(total);
    ScreenTriangle* const written = out.data();

    // Second pass: the drawn triangles, straight to their place.
    parallelForRange(pieceCount, 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t p = begin; p < end; ++p) {
            const FusedPiece& piece = pieces_[p];
            std::size_t next = piece.offset;
            std::size_t staged = 0;
            const std::size_t last = std::min(triangleCount, (p + 1) * kTrianglesPerTask);
            for (std::size_t i = p * kTrianglesPerTask; i < last; ++i) {
                const std::uint8_t fate = fates[i];
                if (fate == kFateNothingDrawn) continue;
                if (fate == kFateStaged) {
                    while (staged < piece.staged.size() && piece.staged[staged].primitiveIndex == i)
                        written[next++] = piece.staged[staged++];
                    continue;
                }
                const FrontEndVertex& a = records[indices[3 * i]];
                const FrontEndVertex& b = records[indices[3 * i + 1]];
                const FrontEndVertex& c = records[indices[3 * i + 2]];
                ScreenTriangle& t = written[next++];
                t.vertices = {a.screen, b.screen, c.screen};
                t.faceNormal = eyeSpaceFaceNormal(a.screen.varyings, b.screen.varyings, c.screen.varyings, mirrored);
                t.mirrored = mirrored;
                t.frontFacing = fate == kFateDrawnFront;
                t.primitiveIndex = static_cast<std::uint32_t>(i);
                t.planesCut = 0;  // inside every plane: drawn whole
            }
        }
    });
}

}  // namespace rasterpipe
