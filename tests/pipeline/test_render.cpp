// The whole pipeline on small scenes: culling, depth, exact colours, anti-aliasing,
// clipping behind the eye, and handedness.
#include <gtest/gtest.h>

#include <rasterpipe/image/color.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/json_scene.hpp>
#include <rasterpipe/scene/primitives.hpp>

using namespace rasterpipe;

namespace {

Scene emptyScene(int width = 32, int height = 32) {
    Scene s;
    s.width = width;
    s.height = height;
    s.camera.cameraToWorld = lookAtCameraToWorld(Vec3d{0, 0, 5}, Vec3d{0, 0, 0}, Vec3d{0, 1, 0});
    s.camera.yfov = 0.8;
    s.camera.znear = 0.5;
    s.camera.zfar = 50;
    s.background = srgbToLinear(*parseHexColor("#336699"));
    return s;
}

MeshInstance unlitInstance(ObjectSpaceMesh mesh, Mat4d model, const char* color) {
    MeshInstance i;
    i.mesh = std::make_shared<ObjectSpaceMesh>(std::move(mesh));
    i.modelToWorld = model;
    i.material.baseColorFactor = srgbToLinear(*parseHexColor(color));
    i.material.shading = ShadingModel::Unlit;
    return i;
}

Srgb8Image render(const Scene& s) { return encodeToSrgb8(renderScene(s).framebuffer.resolve(), false); }

std::array<int, 3> pixel(const Srgb8Image& image, int x, int y) {
    std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 3;
    return {image.bytes[i], image.bytes[i + 1], image.bytes[i + 2]};
}

const std::array<int, 3> kBackground{0x33, 0x66, 0x99};

}  // namespace

TEST(Render, BackgroundRoundTripsExactlyThroughLinearLight) {
    Srgb8Image image = render(emptyScene());
    for (int y = 0; y < 32; y += 7)
        for (int x = 0; x < 32; x += 7) EXPECT_EQ(pixel(image, x, y), kBackground);
}

TEST(Render, UnlitColourIsExact) {
    Scene s = emptyScene();
    s.instances.push_back(unlitInstance(makeCube(), scale(Vec3d{2, 2, 2}), "#4080c0"));
    EXPECT_EQ(pixel(render(s), 16, 16), (std::array<int, 3>{0x40, 0x80, 0xc0}));
}

TEST(Render, BackFacesAreCulledUnlessDoubleSided) {
    Scene s = emptyScene();
    // The triangle faces +z (towards the camera) when unrotated; turned by 180° it faces away.
    Mat4d away = rotateY(std::numbers::pi) * scale(Vec3d{3, 3, 3});
    s.instances.push_back(unlitInstance(makeTriangle({Vec3d{-0.5, -0.5, 0}, Vec3d{0.5, -0.5, 0}, Vec3d{0, 0.5, 0}},
                                                     {Vec4f{1, 1, 1, 1}, Vec4f{1, 1, 1, 1}, Vec4f{1, 1, 1, 1}}),
                                        away, "#ff0000"));
    EXPECT_EQ(pixel(render(s), 16, 16), kBackground);
    s.instances[0].material.doubleSided = true;
    EXPECT_EQ(pixel(render(s), 16, 16), (std::array<int, 3>{255, 0, 0}));
    s.instances[0].material.doubleSided = false;
    s.instances[0].modelToWorld = scale(Vec3d{3, 3, 3});  // facing the camera
    EXPECT_EQ(pixel(render(s), 16, 16), (std::array<int, 3>{255, 0, 0}));
}

TEST(Render, MirroredModelMatrixKeepsOutsideFacesVisible) {
    Scene s = emptyScene();
    s.instances.push_back(unlitInstance(makeCube(), scale(Vec3d{-2, 2, 2}), "#00ff00"));
    EXPECT_EQ(pixel(render(s), 16, 16), (std::array<int, 3>{0, 255, 0}));
}

TEST(Render, NearerSurfaceWinsInEitherOrder) {
    for (bool nearFirst : {true, false}) {
        Scene s = emptyScene();
        MeshInstance nearQuad = unlitInstance(makePlane(1), translate(Vec3d{0, 0, 1}) * rotateX(std::numbers::pi / 2), "#ff0000");
        MeshInstance farQuad = unlitInstance(makePlane(1), translate(Vec3d{0, 0, -1}) * rotateX(std::numbers::pi / 2) * scale(Vec3d{4, 1, 4}), "#0000ff");
        s.instances = nearFirst ? std::vector<MeshInstance>{nearQuad, farQuad} : std::vector<MeshInstance>{farQuad, nearQuad};
        Srgb8Image image = render(s);
        EXPECT_EQ(pixel(image, 16, 16), (std::array<int, 3>{255, 0, 0})) << "near first: " << nearFirst;
        EXPECT_EQ(pixel(image, 16, 6), (std::array<int, 3>{0, 0, 255})) << "near first: " << nearFirst;
    }
}

TEST(Render, MultisamplingBlendsEdgesOnlyInLinearLight) {
    Scene s = emptyScene();
    s.samples = 4;
    s.background = {0, 0, 0, 1};
    // A white square covering the left half exactly up to x = 16 (pixel edges): no pixel is
    // partly covered; then shifted by half a pixel, column 16 is half covered.
    double halfWidth = std::tan(0.4) * 5;  // at the plane z = 0, the view spans ±halfWidth
    auto square = [&](double right) {
        double width = right + halfWidth;  // from the left edge of the view to `right`
        return translate(Vec3d{right - width / 2, 0, 0}) * rotateX(std::numbers::pi / 2) * scale(Vec3d{width, 1, 4 * halfWidth});
    };
    s.instances = {unlitInstance(makePlane(1), square(0.0), "#ffffff")};
    Srgb8Image sharp = render(s);
    EXPECT_EQ(pixel(sharp, 15, 16)[0], 255);
    EXPECT_EQ(pixel(sharp, 16, 16)[0], 0);
    s.instances = {unlitInstance(makePlane(1), square(halfWidth / 32), "#ffffff")};  // +0.5 pixel
    Srgb8Image soft = render(s);
    // Two of the four standard sample positions (x offsets −2/16, 6/16, −6/16, 2/16) lie left
    // of the pixel's centre: coverage 1/2 → linear 0.5 → sRGB 188.
    EXPECT_EQ(pixel(soft, 16, 16)[0], 188);
    EXPECT_EQ(pixel(soft, 15, 16)[0], 255);
}

TEST(Render, FloorReachingBehindTheEyeIsClippedNotMirrored) {
    Scene s = emptyScene(64, 48);
    s.camera.cameraToWorld = lookAtCameraToWorld(Vec3d{0, 1, 0}, Vec3d{0, 1, -10}, Vec3d{0, 1, 0});
    s.instances.push_back(unlitInstance(makePlane(1), scale(Vec3d{100, 1, 100}), "#00ff00"));
    RenderResult result = renderScene(s);
    EXPECT_GT(result.counts.trianglesClipped, 0u);
    Srgb8Image image = encodeToSrgb8(result.framebuffer.resolve(), false);
    // Below the horizon (lower half) is floor, above it is background: a floor not clipped
    // against the near plane would wrap around through w < 0 and paint the top as well.
    EXPECT_EQ(pixel(image, 32, 40), (std::array<int, 3>{0, 255, 0}));
    EXPECT_EQ(pixel(image, 32, 4), kBackground);
}

TEST(Render, LeftHandedSceneMatchesItsMirroredRightHandedTwin) {
    const char* left = R"({"handedness": "left", "image": {"width": 48, "height": 36},
      "camera": {"position": [1, 2, -6], "look_at": [0, 0.5, 0]},
      "objects": [
        {"primitive": "cube", "color": "#c04020", "transform": {"translate": [-1, 0.5, 1], "orientation": {"fixed-xyz": [20, 30, 40]}}},
        {"primitive": "plane", "color": "#20a040", "transform": {"scale": [6, 1, 6]}},
        {"primitive": "triangle", "color": "#2040c0", "transform": {"translate": [1.2, 1, -0.5], "orientation": {"axis-angle": [30, 0, 1, 0]}}}
      ]})";
    // The twin: every z negated; rotations about x and y reversed, about z kept
    // (S·Rx(a)·S = Rx(−a), S·Ry(b)·S = Ry(−b), S·Rz(c)·S = Rz(c) for S = diag(1, 1, −1)).
    // The triangle is mirrored too, so it keeps facing the camera: its vertices' order is
    // reversed in the twin to keep the same front face.
    const char* right = R"({"image": {"width": 48, "height": 36},
      "camera": {"position": [1, 2, 6], "look_at": [0, 0.5, 0]},
      "objects": [
        {"primitive": "cube", "color": "#c04020", "transform": {"translate": [-1, 0.5, -1], "orientation": {"fixed-xyz": [-20, -30, 40]}}},
        {"primitive": "plane", "color": "#20a040", "transform": {"scale": [6, 1, 6]}},
        {"primitive": "triangle", "color": "#2040c0", "vertices": [[0.5, -0.5, 0], [-0.5, -0.5, 0], [0, 0.5, 0]],
         "transform": {"translate": [1.2, 1, 0.5], "orientation": {"axis-angle": [-30, 0, 1, 0]}}}
      ]})";
    Srgb8Image a = render(parseJsonScene(left, "left.json"));
    Srgb8Image b = render(parseJsonScene(right, "right.json"));
    ASSERT_EQ(a.bytes.size(), b.bytes.size());
    int differing = 0;
    for (std::size_t i = 0; i < a.bytes.size(); i += 3)
        if (a.bytes[i] != b.bytes[i] || a.bytes[i + 1] != b.bytes[i + 1] || a.bytes[i + 2] != b.bytes[i + 2]) ++differing;
    // Identical geometry up to rounding in the last bits of the mirrored matrices; lit
    // shading of the same normals. Allow no more than 0.5 % of pixels to differ at all.
    EXPECT_LE(differing, static_cast<int>(a.bytes.size() / 3 / 200));
    // And the picture is not trivially empty: the cube is there.
    int cubePixels = 0;
    for (std::size_t i = 0; i < a.bytes.size(); i += 3)
        if (a.bytes[i] > 2 * a.bytes[i + 2] && a.bytes[i] > 40) ++cubePixels;
    EXPECT_GT(cubePixels, 20);
}
