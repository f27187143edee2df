#include <rasterpipe/pipeline/back_face_cull.hpp>

#include <rasterpipe/raster/fixed_point.hpp>

namespace rasterpipe {

Facing classifyFacing(const ScreenTriangle& triangle) {
    return classifyFacing(triangle.vertices[0].position, triangle.vertices[1].position, triangle.vertices[2].position,
                          triangle.mirrored);
}

Facing classifyFacing(Vec2d p0, Vec2d p1, Vec2d p2, bool mirrored) {
    std::int64_t area = signedDoubleArea(snapToSubpixelGrid(p0), snapToSubpixelGrid(p1), snapToSubpixelGrid(p2));
    if (area == 0) return Facing::Degenerate;
    bool counterClockwiseInNdc = area < 0;  // see signedDoubleArea in fixed_point.hpp
    return counterClockwiseInNdc != mirrored ? Facing::Front : Facing::Back;
}

bool cullBackFace(Facing facing, bool doubleSided) {
    if (facing == Facing::Degenerate) return true;
    return facing == Facing::Back && !doubleSided;
}

}  // namespace rasterpipe
