// Stage 2: world → eye ("world -> eye: rigid transforms", Parent ch. 2).
//
// Implements: the view TM (the inverse of the camera's world transform) applied in double;
// eye space is camera-relative, so after this stage coordinates are small again even when
// the scene sits 1e7 units from the world origin, and narrowing to float later is safe.
// Normals go to eye space too (lighting is done there) and are normalised here.
// Does not implement: per-vertex lighting (lighting is per fragment, in shaders-cpu/).
#pragma once

#include <vector>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/object_to_world.hpp>
#include <rasterpipe/pipeline/varyings.hpp>

namespace rasterpipe {

struct EyeSpaceVertex {
    Vec3d position;      // the camera at the origin looking down −z
    Varyings varyings;   // colour, texcoords, eye-space normal and position
};

struct EyeSpaceMesh {
    std::vector<EyeSpaceVertex> vertices;
    bool mirrored = false;
};

EyeSpaceMesh transformWorldToEye(const WorldSpaceMesh& mesh, const Mat4d& worldToEye);

}  // namespace rasterpipe
