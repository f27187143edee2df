#include <rasterpipe/raster/triangle_setup.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace rasterpipe {

namespace {

// For a triangle that runs clockwise on screen (y down): a top edge is horizontal and runs
// left to right; a left edge runs upwards (towards smaller y).
bool isTopLeftEdge(FixedPoint2 a, FixedPoint2 b) {
    bool top = a.y == b.y && b.x > a.x;
    bool left = b.y < a.y;
    return top || left;
}

EdgeFunction makeEdge(FixedPoint2 a, FixedPoint2 b) {
    EdgeFunction e;
    e.stepX = -(b.y - a.y);
    e.stepY = b.x - a.x;
    e.origin = a;
    e.topLeft = isTopLeftEdge(a, b);
    e.bias = e.topLeft ? 0 : -1;
    return e;
}

int floorDiv(std::int64_t value, std::int64_t divisor) {
    std::int64_t q = value / divisor;
    if ((value % divisor != 0) && ((value < 0) != (divisor < 0))) --q;
    return static_cast<int>(q);
}

}  // namespace

TriangleSetup setupTriangle(const ScreenTriangle& triangle) {
    TriangleSetup s;
    s.vertices = triangle.vertices;
    for (int i = 0; i < 3; ++i) s.snapped[i] = snapToSubpixelGrid(s.vertices[i].position);
    s.doubleArea = signedDoubleArea(s.snapped[0], s.snapped[1], s.snapped[2]);
    if (s.doubleArea == 0) return s;
    if (s.doubleArea < 0) {  // make it clockwise on screen so that "inside" is positive
        std::swap(s.vertices[1], s.vertices[2]);
        std::swap(s.snapped[1], s.snapped[2]);
        std::swap(s.originalIndex[1], s.originalIndex[2]);
        s.doubleArea = -s.doubleArea;
    }
    s.edges[0] = makeEdge(s.snapped[1], s.snapped[2]);
    s.edges[1] = makeEdge(s.snapped[2], s.snapped[0]);
    s.edges[2] = makeEdge(s.snapped[0], s.snapped[1]);
    std::int64_t minX = std::min({s.snapped[0].x, s.snapped[1].x, s.snapped[2].x});
    std::int64_t maxX = std::max({s.snapped[0].x, s.snapped[1].x, s.snapped[2].x});
    std::int64_t minY = std::min({s.snapped[0].y, s.snapped[1].y, s.snapped[2].y});
    std::int64_t maxY = std::max({s.snapped[0].y, s.snapped[1].y, s.snapped[2].y});
    // λ0 of the unsnapped triangle a b c at p is cross(b − p, c − p) / cross(b − a, c − a),
    // affine in p; relative to a it is 1 + ((b.y − c.y)·p'x + (c.x − b.x)·p'y) / area, and λ1
    // is ((c.y − a.y)·p'x + (a.x − c.x)·p'y) / area (p' = p − a): no large products cancel.
    const Vec2d& a = s.vertices[0].position;
    const Vec2d& b = s.vertices[1].position;
    const Vec2d& c = s.vertices[2].position;
    double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) > 0 && std::isfinite(area)) {
        s.attributeOrigin = a;
        s.dLambda0 = Vec2d{b.y - c.y, c.x - b.x} / area;
        s.dLambda1 = Vec2d{c.y - a.y, a.x - c.x} / area;
        s.attributePlanesValid = true;
    }
    s.minX = floorDiv(minX, kSubpixelScale);
    s.maxX = floorDiv(maxX, kSubpixelScale);
    s.minY = floorDiv(minY, kSubpixelScale);
    s.maxY = floorDiv(maxY, kSubpixelScale);
    return s;
}

FixedPoint2 samplePosition(int x, int y, int offsetX16, int offsetY16) {
    constexpr std::int64_t kUnitsPerOffset = kSubpixelScale / 16;
    return {x * kSubpixelScale + kSubpixelHalf + offsetX16 * kUnitsPerOffset,
            y * kSubpixelScale + kSubpixelHalf + offsetY16 * kUnitsPerOffset};
}

bool coversPoint(const TriangleSetup& setup, FixedPoint2 p) {
    if (setup.doubleArea == 0) return false;
    for (const EdgeFunction& e : setup.edges)
        if (e.evaluate(p) + e.bias < 0) return false;
    return true;
}

Vec3d barycentricAt(const TriangleSetup& setup, FixedPoint2 p) {
    double inverseArea = 1.0 / static_cast<double>(setup.doubleArea);
    double l0 = static_cast<double>(setup.edges[0].evaluate(p)) * inverseArea;
    double l1 = static_cast<double>(setup.edges[1].evaluate(p)) * inverseArea;
    return {l0, l1, 1.0 - l0 - l1};
}

Vec3d attributeBarycentricsAt(const TriangleSetup& setup, Vec2d p) {
    if (!setup.attributePlanesValid) {
        FixedPoint2 q{static_cast<std::int64_t>(std::floor(p.x * kSubpixelScale)),
                      static_cast<std::int64_t>(std::floor(p.y * kSubpixelScale))};
        return barycentricAt(setup, q);
    }
    Vec2d d = p - setup.attributeOrigin;
    double l0 = 1.0 + (setup.dLambda0.x * d.x + setup.dLambda0.y * d.y);
    double l1 = setup.dLambda1.x * d.x + setup.dLambda1.y * d.y;
    return {l0, l1, 1.0 - l0 - l1};
}

double interpolateDepth(const TriangleSetup& setup, const Vec3d& lambda) {
    double z = lambda.x * setup.vertices[0].depth + lambda.y * setup.vertices[1].depth +
               lambda.z * setup.vertices[2].depth;
    return std::clamp(z, 0.0, 1.0);
}

Varyings interpolateVaryings(const TriangleSetup& setup, const Vec3d& lambda) {
    double q0 = lambda.x * setup.vertices[0].inverseW;
    double q1 = lambda.y * setup.vertices[1].inverseW;
    double q2 = lambda.z * setup.vertices[2].inverseW;
    double inverse = 1.0 / (q0 + q1 + q2);
    q0 *= inverse;
    q1 *= inverse;
    q2 *= inverse;
    Varyings r;
    const auto& a = setup.vertices[0].varyings.values;
    const auto& b = setup.vertices[1].varyings.values;
    const auto& c = setup.vertices[2].varyings.values;
    for (int i = 0; i < kVaryingCount; ++i) r.values[i] = static_cast<float>(q0 * a[i] + q1 * b[i] + q2 * c[i]);
    return r;
}

void interpolateTexcoords(const TriangleSetup& setup, const Vec3d& lambda, Vec2f& texcoord0, Vec2f& texcoord1) {
    double q0 = lambda.x * setup.vertices[0].inverseW;
    double q1 = lambda.y * setup.vertices[1].inverseW;
    double q2 = lambda.z * setup.vertices[2].inverseW;
    double inverse = 1.0 / (q0 + q1 + q2);
    q0 *= inverse;
    q1 *= inverse;
    q2 *= inverse;
    auto blend = [&](int slot) {
        return static_cast<float>(q0 * setup.vertices[0].varyings.values[slot] +
                                  q1 * setup.vertices[1].varyings.values[slot] +
                                  q2 * setup.vertices[2].varyings.values[slot]);
    };
    texcoord0 = {blend(kVaryingTexcoordU), blend(kVaryingTexcoordV)};
    texcoord1 = {blend(kVaryingTexcoord1U), blend(kVaryingTexcoord1V)};
}

}  // namespace rasterpipe
