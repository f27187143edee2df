#include <rasterpipe/pipeline/eye_to_clip.hpp>

#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

ClipSpaceMesh projectEyeToClip(const EyeSpaceMesh& mesh, const Mat4d& eyeToClip) {
    ClipSpaceMesh out;
    out.mirrored = mesh.mirrored;
    out.vertices.resize(mesh.vertices.size());
    parallelForRange(mesh.vertices.size(), kVerticesPerTask, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            out.vertices[i] = projectVertexToClip(mesh.vertices[i], eyeToClip);
        }
    });
    return out;
}

const char* frustumPlaneName(int plane) {
    static const char* const kNames[kFrustumPlaneCount] = {"left", "right", "bottom", "top", "near", "far"};
    return plane >= 0 && plane < kFrustumPlaneCount ? kNames[plane] : "?";
}

double planeDistance(const Vec4d& p, int plane) {
    switch (plane) {
        case kPlaneLeft: return p.w + p.x;
        case kPlaneRight: return p.w - p.x;
        case kPlaneBottom: return p.w + p.y;
        case kPlaneTop: return p.w - p.y;
        case kPlaneNear: return p.w + p.z;
        default: return p.w - p.z;
    }
}

std::uint8_t computeOutcode(const Vec4d& p) {
    std::uint8_t code = 0;
    for (int plane = 0; plane < kFrustumPlaneCount; ++plane)
        if (planeDistance(p, plane) < 0) code |= static_cast<std::uint8_t>(1u << plane);
    return code;
}

}  // namespace rasterpipe
