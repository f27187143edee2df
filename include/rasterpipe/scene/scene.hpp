// The in-memory scene that the renderer draws: what both loaders (the JSON scene format and
// glTF 2.0) produce, and nothing more. Handedness and units are resolved by the loaders:
// everything here is right-handed, in the scene's units, angles in radians.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/mesh.hpp>
#include <rasterpipe/scene/camera.hpp>
#include <rasterpipe/scene/material.hpp>

namespace rasterpipe {

struct Light {
    enum class Kind { Directional, Point, Ambient };
    Kind kind = Kind::Directional;
    Vec3d direction{0, 0, -1};  // world space, the direction the light travels (directional)
    Vec3d position{0, 0, 0};    // world space (point)
    Vec3f color{1, 1, 1};       // linear light
    float intensity = 1;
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
    // When empty, the renderer adds the documented default lights (docs/scene-format.md).
    std::vector<Light> lights;
    Vec4f background{0, 0, 0, 1};  // linear light, straight alpha
    int width = 640, height = 480;
    int samples = 1;
    // Problems a loader could go on after ("FILE: PLACE: PROBLEM"), e.g. a missing glTF
    // texture; `rasterpipe render` prints them to stderr.
    std::vector<std::string> warnings;
};

}  // namespace rasterpipe
