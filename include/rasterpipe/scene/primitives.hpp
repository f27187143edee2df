// The built-in primitives of the JSON scene format. Each fits the unit cube [−0.5, 0.5]³
// centred on the origin (so "scale" gives its size), has outward normals, texture
// coordinates, and counter-clockwise front faces seen from outside.
#pragma once

#include <array>

#include <rasterpipe/pipeline/mesh.hpp>

namespace rasterpipe {

// Side 1; four vertices per face so each face has its own normal and its own UV square.
ObjectSpaceMesh makeCube();

// Radius 0.5, poles on ±y; `segments` around (≥ 3), `rings` from pole to pole (≥ 2).
ObjectSpaceMesh makeUvSphere(int segments, int rings);

// 1 × 1 in the x–z plane, facing +y, divided into `subdivisions`² quads (≥ 1).
ObjectSpaceMesh makePlane(int subdivisions);

// One triangle; the default is (−0.5, −0.5, 0), (0.5, −0.5, 0), (0, 0.5, 0), facing +z.
ObjectSpaceMesh makeTriangle(const std::array<Vec3d, 3>& positions, const std::array<Vec4f, 3>& colors);

}  // namespace rasterpipe
