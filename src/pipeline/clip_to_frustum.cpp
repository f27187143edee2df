#include <rasterpipe/pipeline/clip_to_frustum.hpp>

#include <algorithm>
#include <cmath>

namespace rasterpipe {

namespace {

// The crossing of plane `plane` on the segment from `inside` to `outside`, always evaluated
// in that direction so that a shared edge yields the same point from both triangles.
ClippedVertex intersect(const ClippedVertex& inside, const ClippedVertex& outside, int plane) {
    double dIn = planeDistance(inside.vertex.position, plane);
    double dOut = planeDistance(outside.vertex.position, plane);
    double t = dIn / (dIn - dOut);  // dIn ≥ 0 > dOut, so the denominator is positive
    ClippedVertex r;
    r.vertex.position = lerp(inside.vertex.position, outside.vertex.position, t);
    r.vertex.varyings = lerpVaryings(inside.vertex.varyings, outside.vertex.varyings, t);
    r.weights = lerp(inside.weights, outside.weights, t);
    r.createdByPlane = plane;
    return r;
}

}  // namespace

bool isRepresentableClipPosition(const Vec4d& p) {
    for (int i = 0; i < 4; ++i)
        if (!(std::abs(p[i]) <= kMaxClipCoordinate)) return false;  // NaN fails too
    return true;
}

ClippedPolygon clipToFrustum(const ClipSpaceTriangle& triangle) {
    ClippedPolygon result;
    for (const ClipSpaceVertex& v : triangle.vertices) {
        if (!isRepresentableClipPosition(v.position)) {
            result.unrepresentable = true;
            return result;
        }
    }
    std::uint8_t allOr = 0, allAnd = 0xff;
    for (int i = 0; i < 3; ++i) {
        result.outcodes[i] = computeOutcode(triangle.vertices[i].position);
        allOr |= result.outcodes[i];
        allAnd &= result.outcodes[i];
    }
    if (allAnd != 0) {  // every vertex outside one and the same plane
        result.triviallyRejected = true;
        return result;
    }
    if (allOr == 0) {  // every vertex inside every plane: the triangle as it is
        for (const ClipSpaceVertex& v : triangle.vertices) {
            if (v.position.w < kMinVisibleClipW) {  // 1/w would overflow; (0, 0, 0, 0) is inside every plane
                result.unrepresentable = true;
                return result;
            }
        }
        for (int i = 0; i < 3; ++i) {
            result.vertices[static_cast<std::size_t>(i)].vertex = triangle.vertices[i];
            result.vertices[static_cast<std::size_t>(i)].weights =
                Vec3d{i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0};
        }
        result.count = 3;
        result.triviallyAccepted = true;
        return result;  // the common case: no clipping buffers made
    }
    std::array<ClippedVertex, kMaxClippedVertices> buffers[2];
    for (int i = 0; i < 3; ++i) {
        buffers[0][i].vertex = triangle.vertices[i];
        buffers[0][i].weights = Vec3d{i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0};
    }
    int count = 3;
    int current = 0;
    {
        for (int plane = 0; plane < kFrustumPlaneCount && count > 0; ++plane) {
            if (!(allOr & (1u << plane))) continue;  // no input vertex outside this plane
            const auto& in = buffers[current];
            auto& out = buffers[1 - current];
            int outCount = 0;
            bool cut = false;
            for (int i = 0; i < count; ++i) {
                const ClippedVertex& a = in[i];
                const ClippedVertex& b = in[(i + 1) % count];
                bool aInside = planeDistance(a.vertex.position, plane) >= 0;
                bool bInside = planeDistance(b.vertex.position, plane) >= 0;
                if (aInside) out[outCount++] = a;
                if (aInside != bInside) {
                    out[outCount++] = aInside ? intersect(a, b, plane) : intersect(b, a, plane);
                    cut = true;
                }
            }
            if (cut || outCount < count) result.planesCut |= static_cast<std::uint8_t>(1u << plane);
            count = outCount;
            current = 1 - current;
        }
    }
    if (count < 3) count = 0;  // a sliver touching a plane in a point or an edge is invisible
    for (int i = 0; i < count; ++i) {
        if (buffers[current][i].vertex.position.w < kMinVisibleClipW) {  // 1/w would overflow
            result.unrepresentable = true;
            count = 0;
        }
    }
    std::copy(buffers[current].begin(), buffers[current].begin() + count, result.vertices.begin());
    result.count = count;
    return result;
}

ClippedLine clipLineToFrustum(const ClipSpaceLine& line) {
    ClippedLine result;
    const Vec4d& a = line.vertices[0].position;
    const Vec4d& b = line.vertices[1].position;
    if (!isRepresentableClipPosition(a) || !isRepresentableClipPosition(b)) return result;
    double t0 = 0, t1 = 1;
    for (int plane = 0; plane < kFrustumPlaneCount; ++plane) {
        double da = planeDistance(a, plane), db = planeDistance(b, plane);
        if (da < 0 && db < 0) return result;
        if (da < 0) t0 = std::max(t0, da / (da - db));
        if (db < 0) t1 = std::min(t1, da / (da - db));
    }
    if (t0 > t1) return result;
    for (int i = 0; i < 2; ++i) {
        double t = i == 0 ? t0 : t1;
        result.vertices[i].position = lerp(a, b, t);
        result.vertices[i].varyings = lerpVaryings(line.vertices[0].varyings, line.vertices[1].varyings, t);
        if (result.vertices[i].position.w < kMinVisibleClipW) return result;  // 1/w would overflow
    }
    result.t0 = t0;
    result.t1 = t1;
    result.visible = true;
    return result;
}

}  // namespace rasterpipe
