// The in-memory scene that the renderer draws: what both loaders (the JSON scene format and
// glTF 2.0) produce, and nothing more. Handedness and units are resolved by the loaders:
// everything here is right-handed, in the scene's units, angles in radians.
#pragma once

#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/mesh.hpp>
#include <rasterpipe/scene/camera.hpp>
#include <rasterpipe/scene/environment_light.hpp>
#include <rasterpipe/scene/material.hpp>
#include <rasterpipe/scene/scene_animation.hpp>

namespace rasterpipe {

// A light as KHR_lights_punctual defines it (and the ambient light of JSON scenes).
// Intensity: lux for directional lights, candela for point and spot lights (the
// metallic-roughness shader); the Lambert shader takes it as the illuminance it brings.
struct Light {
    enum class Kind { Directional, Point, Spot, Ambient };
    Kind kind = Kind::Directional;
    Vec3d direction{0, 0, -1};  // world space, unit: the direction the light travels (directional, spot)
    Vec3d position{0, 0, 0};    // world space (point, spot)
    Vec3f color{1, 1, 1};       // linear light
    float intensity = 1;
    double range = std::numeric_limits<double>::infinity();  // point, spot: the range window's end
    double innerConeAngle = 0;                        // spot, radians
    double outerConeAngle = std::numbers::pi / 4;     // spot, radians
};

struct MeshInstance {
    std::string name;
    std::shared_ptr<const ObjectSpaceMesh> mesh;
    Mat4d modelToWorld = Mat4d::identity();  // composed in double through the hierarchy
    Material material;
};

struct Scene {
    std::string sourcePath;  // for messages
    std::vector<MeshInstance> instances;
    Camera camera;
    // When empty (and there is no environment), the renderer uses the documented default
    // lighting (docs/shading.md, "Default lighting").
    std::vector<Light> lights;
    // Image-based lighting (--environment), none when null; with `environmentBackground`
    // the environment is also drawn behind the scene.
    std::shared_ptr<const EnvironmentLight> environment;
    bool environmentBackground = false;
    Vec4f background{0, 0, 0, 1};  // linear light, straight alpha
    int width = 640, height = 480;
    int samples = 1;
    // Problems a loader could go on after ("FILE: PLACE: PROBLEM"), e.g. a missing glTF
    // texture; `rasterpipe render` prints them to stderr.
    std::vector<std::string> warnings;
    // What the scene's animations move (null for a still scene): scene_animation.hpp.
    std::shared_ptr<const SceneAnimation> animation;
};

}  // namespace rasterpipe
