// A downstream program built against the installed rasterpipe package: it turns an
// orientation SPEC into a rotation matrix and renders one unlit triangle through the public
// API, and prints what it got; tests/packaging/install_consumer.sh checks the numbers.
#include <cstdio>
#include <memory>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/spec.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/primitives.hpp>
#include <rasterpipe/scene/scene.hpp>

int main() {
    using namespace rasterpipe;
    // 90° about +z takes +x to +y: the matrix's first column is (0, 1, 0), m[0][1] = −1.
    Orientation quarterTurn = parseOrientation("axis-angle:90,0,0,1");
    std::printf("m01 %.6f m10 %.6f\n", quarterTurn.matrix.m[0][1], quarterTurn.matrix.m[1][0]);

    // A triangle far larger than the orthographic view volume: every pixel is covered.
    Scene scene;
    scene.width = 8;
    scene.height = 8;
    MeshInstance triangle;
    triangle.mesh = std::make_shared<ObjectSpaceMesh>(
        makeTriangle({Vec3d{-10, -10, 0}, Vec3d{10, -10, 0}, Vec3d{0, 10, 0}},
                     {Vec4f{1, 1, 1, 1}, Vec4f{1, 1, 1, 1}, Vec4f{1, 1, 1, 1}}));
    triangle.material.shading = ShadingModel::Unlit;
    triangle.material.baseColorFactor = Vec4f{0.25f, 0.5f, 0.75f, 1.0f};
    scene.instances.push_back(triangle);
    scene.camera.kind = ProjectionKind::Orthographic;
    scene.camera.cameraToWorld = translate(Vec3d{0, 0, 1});
    scene.camera.zfar = 10;
    LinearImage image = renderScene(scene).framebuffer.resolve();
    const Vec4f& centre = image.at(4, 4);
    std::printf("pixel %.4f %.4f %.4f %.4f\n", centre[0], centre[1], centre[2], centre[3]);
    return 0;
}
