// Back-face culling, the last test before rasterization.
//
// Implements: the facing of a screen-space triangle from its snapped (fixed-point) signed
// area, so that culling and rasterization can never disagree about a triangle's orientation.
// Front faces are counter-clockwise in NDC (OpenGL and glTF default); a mirrored mesh
// (negative-determinant model TM) swaps that. Zero-area triangles are always dropped.
// Does not implement: glFrontFace/glCullFace state beyond what glTF needs (doubleSided).
#pragma once

#include <rasterpipe/pipeline/primitive_assembly.hpp>

namespace rasterpipe {

enum class Facing { Front, Back, Degenerate };

Facing classifyFacing(const ScreenTriangle& triangle);
// The same from the three screen positions alone (the fused front end classifies before it
// builds the screen triangle).
Facing classifyFacing(Vec2d p0, Vec2d p1, Vec2d p2, bool mirrored);

// True when a triangle of this facing must not be drawn: degenerate, or back-facing and
// not double-sided.
bool cullBackFace(Facing facing, bool doubleSided);

}  // namespace rasterpipe
