#include <rasterpipe/scene/world_bounds.hpp>

#include <algorithm>
#include <cmath>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

void WorldBounds::add(Vec3d p) {
    for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
    }
}

std::array<Vec3d, 8> WorldBounds::corners() const {
    std::array<Vec3d, 8> result;
    for (int i = 0; i < 8; ++i) {
        result[static_cast<std::size_t>(i)] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    }
    return result;
}

WorldBounds worldBounds(const std::vector<MeshInstance>& instances) {
    WorldBounds bounds;
    for (const MeshInstance& instance : instances) {
        if (!instance.mesh) continue;
        for (const ObjectSpaceVertex& v : instance.mesh->vertices) {
            Vec3d p = transformPoint(instance.modelToWorld, v.position);
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) bounds.add(p);
        }
    }
    return bounds;
}

}  // namespace rasterpipe
