#include <rasterpipe/pipeline/back_face_cull.hpp>

#include <rasterpipe/raster/fixed_point.hpp>

namespace rasterpipe {

Facing classifyFacing(const ScreenTriangle& triangle) {
    std::int64_t area = signedDoubleArea(snapToSubpixelGrid(triangle.vertices[0].position),
                                         snapToSubpixelGrid(triangle.vertices[1].position),
                                         snapToSubpixelGrid(triangle.vertices[2].position));
    if (area == 0) return Facing::Degenerate;
    bool counterClockwiseInNdc = area < 0;  // see signedDoubleArea in fixed_point.hpp
    return counterClockwiseInNdc != triangle.mirrored ? Facing::Front : Facing::Back;
}

bool cullBackFace(Facing facing, bool doubleSided) {
    if (facing == Facing::Degenerate) return true;
    return facing == Facing::Back && !doubleSided;
}

}  // namespace rasterpipe
