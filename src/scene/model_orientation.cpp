#include <rasterpipe/scene/model_orientation.hpp>

#include <string>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/spec.hpp>
#include <rasterpipe/scene/scene.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

namespace rasterpipe {

Mat3d parseOrientSpec(std::string_view spec) {
    try {
        return parseOrientationSpec(spec);
    } catch (const InputError& error) {
        throw InputError("", "--orient", error.problem());
    }
}

Mat4d turnAboutBoundsCentre(const Scene& scene, const Mat3d& rotation) {
    const WorldBounds bounds = worldBounds(scene.instances);
    if (bounds.empty()) return Mat4d::identity();
    const Vec3d centre = bounds.centre();
    return translate(centre) * Mat4d::fromMat3(rotation) * translate(-centre);
}

void turnModel(Scene& scene, const Mat4d& turn) {
    for (MeshInstance& instance : scene.instances) instance.modelToWorld = turn * instance.modelToWorld;
}

void orientModel(Scene& scene, const Mat3d& rotation) { turnModel(scene, turnAboutBoundsCentre(scene, rotation)); }

void orientModel(Scene& scene, std::string_view spec) { orientModel(scene, parseOrientSpec(spec)); }

}  // namespace rasterpipe
