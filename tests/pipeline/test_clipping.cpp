// Frustum clipping in homogeneous clip space (stage 4): every plane, w < 0, several planes.
#include <limits>

#include <gtest/gtest.h>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>

using namespace rasterpipe;

namespace {

ClipSpaceVertex clipVertex(double x, double y, double z, double w, float attribute = 0) {
    ClipSpaceVertex v;
    v.position = {x, y, z, w};
    v.varyings.values[kVaryingTexcoordU] = attribute;
    return v;
}

ClipSpaceTriangle triangle(ClipSpaceVertex a, ClipSpaceVertex b, ClipSpaceVertex c) { return {{a, b, c}}; }

// Every output vertex lies inside all six planes (up to rounding) and is the weighted sum
// of the inputs that its weights say, for the position and for the attribute.
void expectConsistent(const ClippedPolygon& p, const ClipSpaceTriangle& input) {
    for (int i = 0; i < p.count; ++i) {
        const ClippedVertex& v = p.vertices[i];
        for (int plane = 0; plane < kFrustumPlaneCount; ++plane)
            EXPECT_GE(planeDistance(v.vertex.position, plane), -1e-12) << "vertex " << i << " plane " << plane;
        Vec4d expected = input.vertices[0].position * v.weights.x + input.vertices[1].position * v.weights.y +
                         input.vertices[2].position * v.weights.z;
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(v.vertex.position[k], expected[k], 1e-12);
        double attribute = input.vertices[0].varyings.values[kVaryingTexcoordU] * v.weights.x +
                           input.vertices[1].varyings.values[kVaryingTexcoordU] * v.weights.y +
                           input.vertices[2].varyings.values[kVaryingTexcoordU] * v.weights.z;
        EXPECT_NEAR(v.vertex.varyings.values[kVaryingTexcoordU], attribute, 1e-6);
        EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z, 1.0, 1e-12);
    }
}

}  // namespace

TEST(Clipping, InsideIsTriviallyAcceptedUnchanged) {
    auto t = triangle(clipVertex(-0.5, -0.5, 0, 1), clipVertex(0.5, -0.5, 0, 1), clipVertex(0, 0.5, 0.5, 1));
    ClippedPolygon p = clipToFrustum(t);
    EXPECT_TRUE(p.triviallyAccepted);
    EXPECT_EQ(p.planesCut, 0);
    ASSERT_EQ(p.count, 3);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(p.vertices[i].vertex.position, t.vertices[i].position);
        EXPECT_EQ(p.vertices[i].createdByPlane, -1);
    }
}

TEST(Clipping, OutsideOnePlaneIsTriviallyRejected) {
    for (int plane = 0; plane < kFrustumPlaneCount; ++plane) {
        // Move a small inside triangle 3 units out through `plane`.
        Vec4d shift{0, 0, 0, 0};
        shift[static_cast<std::size_t>(plane / 2)] = plane % 2 == 0 ? -3 : 3;
        auto t = triangle(clipVertex(-0.1 + shift.x, -0.1 + shift.y, shift.z, 1),
                          clipVertex(0.1 + shift.x, -0.1 + shift.y, shift.z, 1),
                          clipVertex(shift.x, 0.1 + shift.y, shift.z, 1));
        ClippedPolygon p = clipToFrustum(t);
        EXPECT_TRUE(p.triviallyRejected) << frustumPlaneName(plane);
        EXPECT_EQ(p.count, 0);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(p.outcodes[i], 1u << plane) << frustumPlaneName(plane);
    }
}

TEST(Clipping, OutsideTwoPlanesButNoCommonOneIsClippedAway) {
    // Left of the frustum at one end, above it at the other: no single plane rejects it,
    // but nothing of it is inside (it passes the top-left corner outside).
    auto t = triangle(clipVertex(-3, 0.9, 0, 1), clipVertex(-3, 1.1, 0, 1), clipVertex(-0.9, 3, 0, 1));
    ClippedPolygon p = clipToFrustum(t);
    EXPECT_FALSE(p.triviallyRejected);
    EXPECT_EQ(p.count, 0);
}

TEST(Clipping, CrossingEachPlaneCutsAtTheRightPlaceWithInterpolatedAttributes) {
    for (int plane = 0; plane < kFrustumPlaneCount; ++plane) {
        int axis = plane / 2;
        double sign = plane % 2 == 0 ? -1 : 1;
        // Vertex 2 sticks out to 3 along the plane's axis; vertices 0, 1 are inside at 0.
        auto at = [&](double along, double other, float attribute) {
            Vec4d p{0, 0, 0, 1};
            p[static_cast<std::size_t>(axis)] = along * sign;
            p[static_cast<std::size_t>((axis + 1) % 3)] = other;
            return clipVertex(p.x, p.y, p.z, p.w, attribute);
        };
        auto t = triangle(at(0, -0.5, 0), at(0, 0.5, 1), at(3, 0, 3));
        ClippedPolygon p = clipToFrustum(t);
        ASSERT_EQ(p.count, 4) << frustumPlaneName(plane);
        EXPECT_EQ(p.planesCut, 1u << plane);
        expectConsistent(p, t);
        int created = 0;
        for (int i = 0; i < p.count; ++i) {
            if (p.vertices[i].createdByPlane < 0) continue;
            ++created;
            EXPECT_EQ(p.vertices[i].createdByPlane, plane);
            // On the plane: |coordinate| = w = 1, reached a third of the way to vertex 2.
            EXPECT_NEAR(p.vertices[i].vertex.position[static_cast<std::size_t>(axis)], sign, 1e-15);
            EXPECT_NEAR(p.vertices[i].weights.z, 1.0 / 3.0, 1e-15);
        }
        EXPECT_EQ(created, 2);
    }
}

TEST(Clipping, NearPlaneWithAVertexBehindTheEye) {
    // A real perspective: near 1, far 10. Vertex 2 is behind the eye (z_eye = +2, w = −2).
    Mat4d projection = perspective(1.2, 1.0, 1.0, 10.0);
    auto project = [&](Vec3d eye, float attribute) {
        ClipSpaceVertex v;
        v.position = projection * Vec4d(eye, 1.0);
        v.varyings.values[kVaryingTexcoordU] = attribute;
        return v;
    };
    auto t = triangle(project({-0.5, 0, -3}, 0), project({0.5, 0, -3}, 1), project({0, 0, 2}, 5));
    ASSERT_LT(t.vertices[2].position.w, 0);
    ClippedPolygon p = clipToFrustum(t);
    EXPECT_TRUE(p.planesCut & (1u << kPlaneNear));
    ASSERT_EQ(p.count, 4);
    expectConsistent(p, t);
    for (int i = 0; i < p.count; ++i) {
        const Vec4d& c = p.vertices[i].vertex.position;
        EXPECT_GT(c.w, 0);  // nothing behind the eye survives
        if (p.vertices[i].createdByPlane == kPlaneNear) {
            // On the near plane: NDC z = −1, i.e. eye z = −1: w = −z_eye = 1.
            EXPECT_NEAR(c.z / c.w, -1, 1e-12);
            EXPECT_NEAR(c.w, 1, 1e-12);
            // The crossing from (±0.5, 0, −3) towards (0, 0, 2) at eye z = −1 is 2/5 of the
            // way (linear in clip space = linear in eye space for the affine part).
            EXPECT_NEAR(p.vertices[i].weights.z, 0.4, 1e-12);
        }
    }
}

TEST(Clipping, AllVerticesBehindTheEyeIsRejected) {
    Mat4d projection = perspective(1.2, 1.0, 1.0, 10.0);
    ClipSpaceTriangle t;
    Vec3d eyes[3] = {{-1, 0, 1}, {1, 0, 1}, {0, 1, 3}};
    for (int i = 0; i < 3; ++i) t.vertices[i].position = projection * Vec4d(eyes[i], 1.0);
    EXPECT_EQ(clipToFrustum(t).count, 0);
}

TEST(Clipping, CrossingTwoPlanesAtOnce) {
    // A triangle over the top-right corner of the frustum: cut by right and top.
    auto t = triangle(clipVertex(0, 0, 0, 1, 0), clipVertex(3, 0.5, 0, 1, 1), clipVertex(0.5, 3, 0, 1, 2));
    ClippedPolygon p = clipToFrustum(t);
    EXPECT_EQ(p.planesCut, (1u << kPlaneRight) | (1u << kPlaneTop));
    // The result is (0, 0), (1, 1/6), the corner (1, 1), (1/6, 1).
    EXPECT_EQ(p.count, 4);
    expectConsistent(p, t);
    bool sawCorner = false;
    for (int i = 0; i < p.count; ++i) {
        const Vec4d& c = p.vertices[i].vertex.position;
        if (std::abs(c.x - 1) < 1e-12 && std::abs(c.y - 1) < 1e-12) sawCorner = true;
    }
    EXPECT_TRUE(sawCorner) << "the frustum's corner (1, 1) is a vertex of the result";
}

TEST(Clipping, TriangleAroundTheFrustumLeavesItsCrossSection) {
    // A huge triangle around the frustum: the result is the frustum's square cross-section.
    auto t = triangle(clipVertex(-20, -20, 0, 1), clipVertex(20, -20, 0, 1), clipVertex(0, 40, 0, 1));
    ClippedPolygon p = clipToFrustum(t);
    EXPECT_EQ(p.count, 4);
    expectConsistent(p, t);
    EXPECT_EQ(p.planesCut, 0b1111);
}

TEST(Clipping, SharedEdgeGivesIdenticalCrossings) {
    // Two triangles share the edge a–b, which crosses the right plane; the crossing point
    // must be bit-identical from both sides (no crack after clipping).
    ClipSpaceVertex a = clipVertex(0.3, -0.2, 0.1, 1), b = clipVertex(2.7, 0.6, -0.3, 1.3);
    ClippedPolygon first = clipToFrustum(triangle(a, b, clipVertex(0, 0.9, 0, 1)));
    ClippedPolygon second = clipToFrustum(triangle(b, a, clipVertex(0.2, -0.9, 0.2, 1)));
    auto crossing = [](const ClippedPolygon& p, double minY, double maxY) {
        for (int i = 0; i < p.count; ++i) {
            const Vec4d& c = p.vertices[i].vertex.position;
            if (p.vertices[i].createdByPlane == kPlaneRight && c.y > minY && c.y < maxY) return c;
        }
        return Vec4d{};
    };
    // The a–b crossing lies between a.y and b.y in both results.
    Vec4d c1 = crossing(first, -0.2, 0.6), c2 = crossing(second, -0.2, 0.6);
    EXPECT_EQ(c1, c2);
    EXPECT_NE(c1.w, 0);
}

TEST(Clipping, LinesAndPoints) {
    ClipSpaceLine line{{clipVertex(-3, 0, 0, 1, 0), clipVertex(3, 0, 0, 1, 6)}};
    ClippedLine l = clipLineToFrustum(line);
    ASSERT_TRUE(l.visible);
    EXPECT_NEAR(l.t0, 1.0 / 3, 1e-15);
    EXPECT_NEAR(l.t1, 2.0 / 3, 1e-15);
    EXPECT_NEAR(l.vertices[0].position.x, -1, 1e-15);
    EXPECT_NEAR(l.vertices[1].varyings.values[kVaryingTexcoordU], 4, 1e-6);
    EXPECT_FALSE(clipLineToFrustum({{clipVertex(2, 0, 0, 1), clipVertex(3, 1, 0, 1)}}).visible);
    EXPECT_TRUE(isPointInsideFrustum(clipVertex(0.5, 0.5, 0.5, 1)));
    EXPECT_FALSE(isPointInsideFrustum(clipVertex(0, 0, 0, -1)));
}

TEST(Clipping, OutcodesNameThePlanes) {
    EXPECT_EQ(computeOutcode({0, 0, 0, 1}), 0);
    EXPECT_EQ(computeOutcode({-2, 0, 0, 1}), 1u << kPlaneLeft);
    EXPECT_EQ(computeOutcode({2, 2, 0, 1}), (1u << kPlaneRight) | (1u << kPlaneTop));
    EXPECT_EQ(computeOutcode({0, -2, 2, 1}), (1u << kPlaneBottom) | (1u << kPlaneFar));
    EXPECT_EQ(computeOutcode({0, 0, -2, 1}), 1u << kPlaneNear);
    EXPECT_STREQ(frustumPlaneName(kPlaneNear), "near");
}

// Found by fuzz/fuzz_geometry: a NaN coordinate compares as inside every plane, and huge ones
// overflow the crossings to NaN; either reached the rasterizer's fixed-point snap (undefined
// behaviour, a bounding box of 2^63 pixels). Such a triangle is dropped whole.
TEST(Clipping, NonFiniteOrHugeCoordinatesAreDroppedWhole) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const ClipSpaceVertex good = clipVertex(0, 0, 0, 1), right = clipVertex(0.5, 0, 0, 1), up = clipVertex(0, 0.5, 0, 1);
    for (ClipSpaceVertex bad : {clipVertex(nan, 0, 0, 1), clipVertex(0, 0, 0, nan), clipVertex(inf, 0, 0, inf),
                                clipVertex(0, -inf, 0, 1), clipVertex(1e300, 1e300, 0, 1e300),
                                clipVertex(0, 0, 0, 2 * kMaxClipCoordinate)}) {
        ClippedPolygon p = clipToFrustum(triangle(good, bad, up));
        EXPECT_TRUE(p.unrepresentable) << bad.position.x << " " << bad.position.w;
        EXPECT_EQ(p.count, 0);
        EXPECT_FALSE(clipLineToFrustum({{good, bad}}).visible);
        EXPECT_FALSE(isPointInsideFrustum(bad));
    }
    // The bound itself is kept, and so is everything of an ordinary size.
    ClippedPolygon atBound = clipToFrustum(triangle(clipVertex(0, 0, 0, kMaxClipCoordinate),
                                                    clipVertex(kMaxClipCoordinate, 0, 0, kMaxClipCoordinate), up));
    EXPECT_FALSE(atBound.unrepresentable);
    EXPECT_GE(atBound.count, 3);
    EXPECT_FALSE(clipToFrustum(triangle(good, right, up)).unrepresentable);
}

// A kept vertex with w below kMinVisibleClipW (0 < w < 1e-100, or the point (0, 0, 0, 0),
// which is inside every plane) would make 1/w overflow in the divide: dropped too.
TEST(Clipping, KeptVerticesWithWTooCloseToZeroAreDropped) {
    const ClipSpaceVertex right = clipVertex(1e-101, 0, 0, 1e-100), up = clipVertex(0, 0.5, 0, 1);
    for (double w : {0.0, std::numeric_limits<double>::denorm_min(), 1e-200}) {
        ClippedPolygon p = clipToFrustum(triangle(clipVertex(0, 0, 0, w), clipVertex(0.5, 0, 0, 1), up));
        EXPECT_TRUE(p.unrepresentable) << w;
        EXPECT_EQ(p.count, 0) << w;
        EXPECT_FALSE(clipLineToFrustum({{clipVertex(0, 0, 0, w), up}}).visible) << w;
        EXPECT_FALSE(isPointInsideFrustum(clipVertex(0, 0, 0, w))) << w;
    }
    // An outside vertex with a tiny w is clipped like any other: its crossings have a sane w.
    ClippedPolygon clipped = clipToFrustum(triangle(clipVertex(5, 0, 0, 1e-300), clipVertex(0, -0.5, 0, 1), up));
    EXPECT_FALSE(clipped.unrepresentable);
    EXPECT_GE(clipped.count, 3);
    EXPECT_FALSE(clipToFrustum(triangle(clipVertex(0, 0, 0, 1e-100), right, up)).unrepresentable);
}
