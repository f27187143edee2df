#include "triangle_barycentrics.hpp"

namespace rasterpipe {

namespace {

// Twice the signed area of (a, b, p): the edge function of edge a → b at p.
double edgeFunction(Vec2d a, Vec2d b, Vec2d p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

}  // namespace

Vec3d screenBarycentricsAt(const ScreenTriangle& triangle, int x, int y) {
    const Vec2d a = triangle.vertices[0].position, b = triangle.vertices[1].position, c = triangle.vertices[2].position;
    const Vec2d p{x + 0.5, y + 0.5};
    const double area = edgeFunction(a, b, c);
    if (area == 0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
    // λ0 is the share of the sub-triangle opposite vertex 0 (edge b → c), and so on.
    const double l0 = edgeFunction(b, c, p) / area, l1 = edgeFunction(c, a, p) / area;
    return {l0, l1, 1 - l0 - l1};
}

Vec3d perspectiveWeightsAt(const ScreenTriangle& triangle, int x, int y) {
    const Vec3d lambda = screenBarycentricsAt(triangle, x, y);
    Vec3d q{lambda.x * triangle.vertices[0].inverseW, lambda.y * triangle.vertices[1].inverseW,
            lambda.z * triangle.vertices[2].inverseW};
    const double sum = q.x + q.y + q.z;
    return sum != 0 ? q / sum : lambda;
}

}  // namespace rasterpipe
