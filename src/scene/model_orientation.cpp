#include <rasterpipe/scene/model_orientation.hpp>

#include <string>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/spec.hpp>
#include <rasterpipe/scene/scene.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

namespace rasterpipe {

void orientModel(Scene& scene, const Mat3d& rotation) {
    const WorldBounds bounds = worldBounds(scene.instances);
    if (bounds.empty()) return;
    const Vec3d centre = bounds.centre();
    const Mat4d turn = translate(centre) * Mat4d::fromMat3(rotation) * translate(-centre);
    for (MeshInstance& instance : scene.instances) instance.modelToWorld = turn * instance.modelToWorld;
}

void orientModel(Scene& scene, std::string_view spec) {
    Mat3d rotation;
    try {
        rotation = parseOrientationSpec(spec);
    } catch (const InputError& error) {
        throw InputError("", "--orient", error.problem());
    }
    orientModel(scene, rotation);
}

}  // namespace rasterpipe
