// The world-space axis-aligned bounding box of a scene's geometry: every vertex of every
// mesh instance, through its model TM. What automatic framing (camera_framing.hpp), the
// glTF loader's default camera and model orientation (model_orientation.hpp) measure.
//
// Implements: the box, its centre, its eight corners.
// Does not implement: tight (oriented) boxes, skinned or morphed extents other than the
// vertices as the instances hold them now (a posed scene's, once pose() has run).
#pragma once

#include <array>
#include <limits>
#include <vector>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

struct MeshInstance;  // scene.hpp

struct WorldBounds {
    // Empty (lo > hi) until a point is added.
    Vec3d lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity()};
    Vec3d hi = -lo;

    bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
    void add(Vec3d p);
    Vec3d centre() const { return (lo + hi) * 0.5; }
    // The eight corners, x fastest then y then z (lo, (hi.x, lo.y, lo.z), …, hi).
    std::array<Vec3d, 8> corners() const;
};

// Over the vertices of every instance with a mesh; non-finite positions are skipped (the
// pipeline drops them too, finite_guard.hpp). Empty when there is no finite vertex.
WorldBounds worldBounds(const std::vector<MeshInstance>& instances);

}  // namespace rasterpipe
