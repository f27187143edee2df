// The classic shaders and debug views of --shader (shaders-cpu/classic_shaders.hpp,
// debug_views.hpp) on whole renders, under both back ends, against values worked out here
// from docs/shading.md's definitions: Gouraud's interpolated vertex lighting against
// Blinn-Phong's per-pixel lighting under a point light, the overdraw counts of two
// overlapping squares drawn in both orders (hidden-surface removal on: the view must turn it
// off), the normals' and depth's 8-bit values, the clipped, facing and wireframe views.
#include <algorithm>

#include <gtest/gtest.h>

#include <rasterpipe/image/srgb.hpp>
#include <rasterpipe/pipeline/aov.hpp>

#include "shading_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::shading_test;

namespace {

constexpr int kSize = 201;
constexpr double kHalf = 2.0;

// A square of side `side` facing +z at height z, centred at (x, y), of colour `color`.
MeshInstance square(double side, Vec3d centre, ShadingModel shading, Vec4f color = {1, 1, 1, 1}) {
    MeshInstance s = instanceOf(makePlane(1), translate(centre) * scale(Vec3d{side, side, side}) * rotateX(kPi / 2), shading);
    s.material.baseColorFactor = color;
    return s;
}

Vec3d displayOf(Vec4f linear) { return {encodeSrgb(linear.x), encodeSrgb(linear.y), encodeSrgb(linear.z)}; }

// `got` is `colour` times one factor in [½, 1] (a head light's), channel for channel
// (1e-5: float shading). `colour`'s largest channel is 1.
void expectHeadLitColour(Vec4f got, Vec3d colour) {
    const double factor = std::max({got.x, got.y, got.z});
    EXPECT_GE(factor, 0.5);
    EXPECT_LE(factor, 1.0);
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(got[c], colour[c] * factor, 1e-5) << "channel " << c;
}

class DebugViews : public ::testing::TestWithParam<RasterBackendKind> {
protected:
    LinearImage render(const Scene& scene, std::optional<DebugView> view, std::optional<ShadingModel> shading = {}) {
        RenderOptions options;
        options.backendKind = GetParam();
        options.view = view;
        options.shading = shading;
        return renderScene(scene, options).framebuffer.resolve();
    }
};

// The pixel under world point (x, y) of orthographicScene(kSize, kHalf).
void pixelAt(double x, double y, int& px, int& py) {
    px = static_cast<int>((x / kHalf + 1) / 2 * kSize);
    py = static_cast<int>((1 - y / kHalf) / 2 * kSize);
}

}  // namespace

// A point light of 4 cd at height 0.5 above the centre of a 2 × 2 white square (two
// triangles, corners at distance 1.5 from the light). Blinn-Phong at the centre:
// E = 4/0.25 = 16, N·L = N·H = 1: colour 16 + 0.04 · 16. Gouraud: the lighting of the
// corners, all alike, E = 4/2.25, N·L = 0.5/1.5, H from L and V = +Z, (N·H)^s with
// s = 2/α² − 2 = 30 for roughness 0.5. Tolerance 1e-4 relative: float shading.
TEST_P(DebugViews, GouraudInterpolatesVertexLightingWhereBlinnPhongLightsEachPixel) {
    Scene s = orthographicScene(kSize, kHalf);
    MeshInstance plane = square(2, {0, 0, 0}, ShadingModel::Gouraud);
    plane.material.metallicFactor = 0;
    plane.material.roughnessFactor = 0.5f;
    s.instances.push_back(plane);
    Light light;
    light.kind = Light::Kind::Point;
    light.position = {0, 0, 0.5};
    light.intensity = 4;
    s.lights.push_back(light);
    const int centre = kSize / 2;
    // Pixel 100's centre is world (0, 0). The four corners are alike, so Gouraud's blend of
    // them is the corner value wherever the pixel lies in the square.
    const Vec3d corner{1, 1, 0};
    const Vec3d toLight = light.position - corner;
    const double d2 = dot(toLight, toLight), e = 4 / d2;
    const Vec3d l = normalize(toLight), h = normalize(l + Vec3d{0, 0, 1});
    const double gouraud = e * l.z + 0.04 * e * std::pow(h.z, 30.0);
    const Vec4f gotGouraud = render(s, {}).at(centre, centre);
    EXPECT_NEAR(gotGouraud.x, gouraud, 1e-4 * gouraud);

    const Vec2d p = pixelCentreInWorld(centre, centre, kSize, kHalf);
    const Vec3d toLightHere = light.position - Vec3d{p.x, p.y, 0};
    const double eHere = 4 / dot(toLightHere, toLightHere);
    const Vec3d lHere = normalize(toLightHere), hHere = normalize(lHere + Vec3d{0, 0, 1});
    const double blinnPhong = eHere * lHere.z + 0.04 * eHere * std::pow(hHere.z, 30.0);
    const Vec4f gotBlinnPhong = render(s, {}, ShadingModel::BlinnPhong).at(centre, centre);
    EXPECT_NEAR(gotBlinnPhong.x, blinnPhong, 1e-4 * blinnPhong);
    EXPECT_GT(gotBlinnPhong.x, 10 * gotGouraud.x);  // the highlight Gouraud misses
}

// Two overlapping squares. Far drawn first, then near: the overlap passes the depth test
// twice (count 2), the rest once. Near first: the far square's fragments in the overlap fail
// (count 1). The heat colours are docs/shading.md's: 1 = display (0.1, 0.1, 0.55),
// 2 = (0, 0.65, 0.9).
TEST_P(DebugViews, OverdrawCountsDepthTestPassesInSubmissionOrder) {
    for (bool farFirst : {true, false}) {
        Scene s = orthographicScene(kSize, kHalf);
        MeshInstance far = square(2, {-0.5, 0, -1}, ShadingModel::Unlit), near = square(2, {0.5, 0, 1}, ShadingModel::Unlit);
        s.instances = farFirst ? std::vector<MeshInstance>{far, near} : std::vector<MeshInstance>{near, far};
        LinearImage image = render(s, DebugView::Overdraw);
        int ox, oy, fx, fy;
        pixelAt(0, 0, ox, oy);      // in both squares
        pixelAt(-1.2, 0, fx, fy);   // in the far one only
        const Vec3d overlap = displayOf(image.at(ox, oy)), single = displayOf(image.at(fx, fy));
        EXPECT_NEAR(single.x, 0.1, 1e-3);
        EXPECT_NEAR(single.z, 0.55, 1e-3);
        if (farFirst) {
            EXPECT_NEAR(overlap.x, 0.0, 1e-3);
            EXPECT_NEAR(overlap.y, 0.65, 1e-3);
            EXPECT_NEAR(overlap.z, 0.9, 1e-3);
        } else {
            EXPECT_NEAR(overlap.x, 0.1, 1e-3);
            EXPECT_NEAR(overlap.z, 0.55, 1e-3);
        }
        const Vec4f background = image.at(2, 2);
        EXPECT_EQ(background.x, s.background.x);  // never drawn: the background
    }
}

// A square facing the camera: n = +Z, 8-bit value (0.5, 0.5, 1); tilted by 30° about +Y:
// n = (sin 30°, 0, cos 30°) → (0.75, 0.5, 0.933).
TEST_P(DebugViews, NormalsAreWrittenAsHalfNPlusHalf) {
    Scene s = orthographicScene(kSize, kHalf);
    s.instances.push_back(square(1, {-1, 0, 0}, ShadingModel::Unlit));
    MeshInstance tilted = square(1, {1, 0, 0}, ShadingModel::Unlit);
    tilted.modelToWorld = translate(Vec3d{1, 0, 0}) * rotateY(kPi / 6) * rotateX(kPi / 2);
    s.instances.push_back(tilted);
    LinearImage image = render(s, DebugView::Normals);
    int px, py;
    pixelAt(-1, 0, px, py);
    Vec3d facing = displayOf(image.at(px, py));
    EXPECT_NEAR(facing.x, 0.5, 1e-4);
    EXPECT_NEAR(facing.y, 0.5, 1e-4);
    EXPECT_NEAR(facing.z, 1.0, 1e-4);
    pixelAt(1, 0, px, py);
    Vec3d t = displayOf(image.at(px, py));
    EXPECT_NEAR(t.x, 0.5 + 0.5 * std::sin(kPi / 6), 1e-4);
    EXPECT_NEAR(t.y, 0.5, 1e-4);
    EXPECT_NEAR(t.z, 0.5 + 0.5 * std::cos(kPi / 6), 1e-4);
}

// Squares at z = 1 and z = −2 (eye distances 9 and 12): the nearest is white (1), the
// farthest 0.1, and a third between them at z = −0.5 (distance 10.5) is halfway: 0.55.
TEST_P(DebugViews, DepthIsAGreyRampOverTheFramesRange) {
    Scene s = orthographicScene(kSize, kHalf);
    s.instances.push_back(square(0.8, {-1.2, 0, 1}, ShadingModel::Unlit));
    s.instances.push_back(square(0.8, {0, 0, -0.5}, ShadingModel::Unlit));
    s.instances.push_back(square(0.8, {1.2, 0, -2}, ShadingModel::Unlit));
    LinearImage image = render(s, DebugView::Depth);
    const double expected[3] = {1.0, 0.55, 0.1};
    for (int i = 0; i < 3; ++i) {
        int px, py;
        pixelAt(-1.2 + 1.2 * i, 0, px, py);
        EXPECT_NEAR(displayOf(image.at(px, py)).x, expected[i], 1e-4) << i;
    }
}

// A square cut by the frustum's left plane shows the highlight (1, 0.05, 0.6) scaled by the
// head light (between ½ and 1); a square inside keeps its unlit colour exactly.
TEST_P(DebugViews, ClippedTrianglesAreHighlighted) {
    Scene s = orthographicScene(kSize, kHalf);
    s.instances.push_back(square(1, {-2, 0, 0}, ShadingModel::Unlit, {0.2f, 0.4f, 0.6f, 1}));
    s.instances.push_back(square(1, {1, 0, 0}, ShadingModel::Unlit, {0.2f, 0.4f, 0.6f, 1}));
    LinearImage image = render(s, DebugView::Clipped);
    int px, py;
    pixelAt(-1.8, 0, px, py);
    expectHeadLitColour(image.at(px, py), {1, 0.05, 0.6});
    pixelAt(1, 0, px, py);
    const Vec4f whole = image.at(px, py);
    EXPECT_FLOAT_EQ(whole.x, 0.2f);
    EXPECT_FLOAT_EQ(whole.y, 0.4f);
    EXPECT_FLOAT_EQ(whole.z, 0.6f);
}

// A double-sided square turned away from the camera shows the back colour (1, 0.1, 0.05),
// one facing it the front colour (0.1, 0.3, 1), each times the head light.
TEST_P(DebugViews, FacingColoursFrontAndBackFaces) {
    Scene s = orthographicScene(kSize, kHalf);
    MeshInstance front = square(1, {-1, 0, 0}, ShadingModel::Unlit), back = square(1, {1, 0, 0}, ShadingModel::Unlit);
    back.modelToWorld = translate(Vec3d{1, 0, 0}) * rotateY(kPi) * rotateX(kPi / 2);
    back.material.doubleSided = true;
    s.instances = {front, back};
    LinearImage image = render(s, DebugView::Facing);
    int px, py;
    pixelAt(-1, 0, px, py);
    expectHeadLitColour(image.at(px, py), {0.1, 0.3, 1});
    pixelAt(1, 0, px, py);
    expectHeadLitColour(image.at(px, py), {1, 0.1, 0.05});
}

// A white unlit square 50 pixels wide, its left edge on pixel column 75's left border: the
// line's coverage is clamp(1.25/2 + ½ − d, 0, 1) at distance d from the edge (docs/shading.md),
// so column 75 (d = ½) is 1 − 0.625 black over white, column 76 (d = 1.5) white, and a pixel
// 10 columns inside white.
TEST_P(DebugViews, WireframeDrawsTheEdgesOverTheShading) {
    Scene s = orthographicScene(200, kHalf);
    s.instances.push_back(square(1, {0, 0, 0}, ShadingModel::Unlit));
    LinearImage image = render(s, DebugView::Wireframe);
    EXPECT_NEAR(image.at(75, 100).x, 0.375f, 1e-5);  // 1e-5: the barycentrics' rounding
    EXPECT_EQ(image.at(76, 100).x, 1.0f);
    EXPECT_EQ(image.at(85, 90).x, 1.0f);
}

// The AOVs for an OpenEXR file: a square at z = 1 seen from z = 10 has depth 9 (scene units),
// normal (0, 0, 1) and its base colour as albedo, lit or not; where nothing was drawn all
// three are transparent black. For a PNG the depth is the view's ramp (the only surface is
// the nearest: white). The files sit next to the main one.
TEST_P(DebugViews, AovsHoldDepthNormalAndAlbedo) {
    Scene s = orthographicScene(kSize, kHalf);
    s.instances.push_back(square(1, {0, 0, 1}, ShadingModel::MetallicRoughness, {0.2f, 0.4f, 0.8f, 1}));
    s.lights.push_back(directionalLight({0, 0, -1}, 3));
    RenderOptions options;
    options.backendKind = GetParam();
    const int c = kSize / 2;
    const Vec4f depth = renderAov(s, options, Aov::Depth, true).at(c, c);
    EXPECT_FLOAT_EQ(depth.x, 9.0f);
    const Vec4f normal = renderAov(s, options, Aov::Normal, true).at(c, c);
    EXPECT_FLOAT_EQ(normal.x, 0.0f);
    EXPECT_FLOAT_EQ(normal.z, 1.0f);
    const LinearImage albedo = renderAov(s, options, Aov::Albedo, true);
    EXPECT_FLOAT_EQ(albedo.at(c, c).x, 0.2f);
    EXPECT_FLOAT_EQ(albedo.at(c, c).z, 0.8f);
    EXPECT_EQ(albedo.at(1, 1).w, 0.0f);
    EXPECT_EQ(renderAov(s, options, Aov::Depth, true).at(1, 1).x, 0.0f);
    EXPECT_NEAR(displayOf(renderAov(s, options, Aov::Depth, false).at(c, c)).x, 1.0, 1e-6);
    EXPECT_EQ(aovPath("out/frame.exr", Aov::Depth), std::filesystem::path("out/frame.depth.exr"));
    EXPECT_EQ(aovPath("a.b.png", Aov::Albedo), std::filesystem::path("a.b.albedo.png"));
}

INSTANTIATE_TEST_SUITE_P(BothBackEnds, DebugViews,
                         ::testing::Values(RasterBackendKind::Reference, RasterBackendKind::Tiled),
                         [](const auto& info) { return std::string(rasterBackendName(info.param)); });

// Every name of --shader names exactly one shader or view, and that one's name is the name.
TEST(ShaderChoice, EveryNameParsesToItsShaderOrView) {
    for (const char* name : kShaderChoiceNameList) {
        const std::optional<ShaderChoice> choice = shaderChoiceNamed(name);
        ASSERT_TRUE(choice) << name;
        ASSERT_NE(choice->shading.has_value(), choice->view.has_value()) << name;
        EXPECT_STREQ(choice->shading ? shadingModelName(*choice->shading) : debugViewName(*choice->view), name);
    }
    EXPECT_FALSE(shaderChoiceNamed("phong"));
    EXPECT_FALSE(shaderChoiceNamed(""));
}
