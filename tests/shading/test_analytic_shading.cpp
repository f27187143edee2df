// The metallic-roughness shader against glTF 2.0 Appendix B computed independently
// (shading_test_support.hpp), on whole renders: a sphere under a directional light, a
// normal-mapped square, an emissive-only material.
#include <gtest/gtest.h>

#include "shading_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::shading_test;

namespace {

constexpr int kSize = 200;
constexpr double kHalf = 1.25;

// A unit sphere (finely tessellated so that the interpolated normal is the sphere's within
// ~1e-4) of a white rough dielectric.
Scene litSphere(Light light, float roughness, float metallic) {
    Scene s = orthographicScene(kSize, kHalf);
    MeshInstance sphere = instanceOf(makeUvSphere(512, 256), scale(Vec3d{2, 2, 2}), ShadingModel::MetallicRoughness);
    sphere.material.roughnessFactor = roughness;
    sphere.material.metallicFactor = metallic;
    s.instances.push_back(sphere);
    s.lights.push_back(light);
    return s;
}

// The sphere's normal under pixel (px, py) (orthographic view down −z).
Vec3d sphereNormalAt(int px, int py) {
    Vec2d p = pixelCentreInWorld(px, py, kSize, kHalf);
    return {p.x, p.y, std::sqrt(1 - p.x * p.x - p.y * p.y)};
}

// Pixel coordinates of the sphere point with unit normal n (n.z > 0).
void pixelOf(Vec3d n, int& px, int& py) {
    px = static_cast<int>((n.x / kHalf + 1) / 2 * kSize);
    py = static_cast<int>((1 - n.y / kHalf) / 2 * kSize);
}

}  // namespace

// A directional light of 3 lux from 60° to the right of the view direction: at the point
// facing the light (N·L = 1, N·V = ½) and at a point with N·L = cos 60° the radiance is
// BRDF · E · N·L, evaluated in double from the spec. Tolerance 2e-3 relative: the mesh's
// interpolated normal differs from the sphere's by ~1e-4 and the pixel centre is not
// exactly at the named point (its own normal is used).
TEST(AnalyticShading, SphereRadianceUnderDirectionalLightOfKnownLux) {
    const double angle = kPi / 3;
    const Vec3d towardsLight{std::sin(angle), 0, std::cos(angle)};
    const float lux = 3;
    for (float roughness : {1.0f, 0.5f}) {
        Scene s = litSphere(directionalLight(-towardsLight, lux), roughness, 0);
        LinearImage image = renderScene(s).framebuffer.resolve();
        for (Vec3d target : {towardsLight, Vec3d{0, 0, 1}, normalize(Vec3d{0.3, 0.5, 0.6})}) {
            int px, py;
            pixelOf(target, px, py);
            Vec3d n = sphereNormalAt(px, py);
            Vec3d expected = referenceBrdf({1, 1, 1}, 0, roughness, n, {0, 0, 1}, towardsLight) * (lux * dot(n, towardsLight));
            Vec4f got = image.at(px, py);
            EXPECT_NEAR(got.x, expected.x, 2e-3 * expected.x) << "roughness " << roughness << " pixel " << px << "," << py;
            EXPECT_NEAR(got.y, expected.y, 2e-3 * expected.y);
        }
    }
}

// Pure Lambert: with roughness 1 (α = 1) D = 1/π and ν = 1/(2(|N·V| + |N·L|)); at N = V = L,
// F = 0.04 and radiance = E · (0.96/π + 0.04 / (4π)). A known number, written out by hand:
// 3 lux → 0.92631 (3 × (0.305577 + 0.003183)).
TEST(AnalyticShading, LambertTermAtNormalIncidenceIsKnown) {
    Scene s = litSphere(directionalLight({0, 0, -1}, 3), 1, 0);
    int px, py;
    pixelOf({0, 0, 1}, px, py);
    Vec3d n = sphereNormalAt(px, py);  // within 0.5 px of the pole: N·L ≈ 1 − 1e-5
    double expected = 3 * (0.96 / kPi * n.z + 0.04 / (4 * kPi));
    EXPECT_NEAR(renderedPixel(s, px, py).x, expected, 1e-3);
    EXPECT_NEAR(expected, 0.92631, 1e-4);
}

// A metal reflects no diffuse light: a white metal of roughness 1 at N = V = L gives
// F · D · ν = 1 · (1/π) · 1/4 per lux, and a red one (1, 0, 0) gives 0 in green (F0 = 0 and
// w = 0 at V·H = 1).
TEST(AnalyticShading, MetalHasNoDiffuseAndIsTintedByItsBaseColour) {
    Scene s = litSphere(directionalLight({0, 0, -1}, 2), 1, 1);
    s.instances[0].material.baseColorFactor = {1, 0, 0, 1};
    int px, py;
    pixelOf({0, 0, 1}, px, py);
    Vec3d n = sphereNormalAt(px, py);
    Vec4f got = renderedPixel(s, px, py);
    Vec3d expected = referenceBrdf({1, 0, 0}, 1, 1, n, {0, 0, 1}, {0, 0, 1}) * (2 * n.z);
    EXPECT_NEAR(got.x, expected.x, 1e-3);
    EXPECT_NEAR(expected.x, 2 / (4 * kPi), 1e-3);
    EXPECT_NEAR(got.y, 0, 1e-6);
}

namespace {

// A 2 × 2 square facing +z with glTF-style UVs (v down): ∂P/∂u = +x, −∂P/∂v = +y.
ObjectSpaceMesh flatSquare(bool withTangents) {
    ObjectSpaceMesh m;
    const Vec3d p[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    const Vec2f uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    for (int i = 0; i < 4; ++i) {
        ObjectSpaceVertex v;
        v.position = p[i];
        v.normal = {0, 0, 1};
        v.texcoord = uv[i];
        if (withTangents) v.tangent = {1, 0, 0, 1};
        m.vertices.push_back(v);
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

// A 1 × 1 texture holding one texel (linear data).
TextureBinding constantTexture(Vec4f texel) {
    auto t = std::make_shared<Texture>();
    t->levels.push_back(TextureLevel{1, 1, {texel}});
    TextureBinding b;
    b.texture = t;
    b.sampler.minFilter = TextureFilter::Nearest;
    b.sampler.magFilter = TextureFilter::Nearest;
    return b;
}

}  // namespace

// A normal texture whose one texel encodes the tangent-space normal (sin 30°, 0, cos 30°)
// tilts the square's normal by 30° towards its tangent, +x. Lit by a directional light along
// the tilted normal, the radiance is the BRDF at N·L = 1, N·V = cos 30°; along the
// untilted normal it is the BRDF at N·L = cos 30°, N·V = cos 30°. Both frames (TANGENT, and
// the per-pixel frame without it) must give it.
TEST(AnalyticShading, NormalMapTiltsAFlatSquareByAKnownAngle) {
    const double tilt = kPi / 6;
    const Vec3d tilted{std::sin(tilt), 0, std::cos(tilt)};
    // (n + 1) / 2 per channel, as the texture stores it (§3.9.3).
    const Vec4f texel{static_cast<float>((tilted.x + 1) / 2), 0.5f, static_cast<float>((tilted.z + 1) / 2), 1};
    for (bool withTangents : {true, false}) {
        for (Vec3d towardsLight : {tilted, Vec3d{0, 0, 1}}) {
            Scene s = orthographicScene(64, 1.5);
            MeshInstance square = instanceOf(flatSquare(withTangents), Mat4d::identity(), ShadingModel::MetallicRoughness);
            square.material.metallicFactor = 0;
            square.material.roughnessFactor = 1;
            square.material.normalTexture = constantTexture(texel);
            s.instances.push_back(square);
            s.lights.push_back(directionalLight(-towardsLight, 1));
            Vec3d expected = referenceBrdf({1, 1, 1}, 0, 1, tilted, {0, 0, 1}, towardsLight) * dot(tilted, towardsLight);
            Vec4f got = renderedPixel(s, 32, 32);
            // 1e-4: the texel's 8-bit-free float value reproduces the normal to ~1e-7; the
            // rest is float arithmetic.
            EXPECT_NEAR(got.x, expected.x, 1e-4) << (withTangents ? "TANGENT" : "per-pixel frame");
        }
    }
    // And the untilted square differs, so the check above can fail.
    Vec3d flat = referenceBrdf({1, 1, 1}, 0, 1, {0, 0, 1}, {0, 0, 1}, tilted) * std::cos(tilt);
    Vec3d tiltedValue = referenceBrdf({1, 1, 1}, 0, 1, tilted, {0, 0, 1}, tilted);
    EXPECT_GT(std::abs(flat.x - tiltedValue.x), 0.01);
}

// A mirrored texture layout (u running right to left) flips the per-pixel frame's tangent:
// the same texel tilts the normal towards −x.
TEST(AnalyticShading, PerPixelFrameFollowsMirroredTextureCoordinates) {
    const double tilt = kPi / 6;
    const Vec3d mirrored{-std::sin(tilt), 0, std::cos(tilt)};
    const Vec4f texel{static_cast<float>((std::sin(tilt) + 1) / 2), 0.5f, static_cast<float>((std::cos(tilt) + 1) / 2), 1};
    Scene s = orthographicScene(64, 1.5);
    ObjectSpaceMesh mesh = flatSquare(false);
    for (ObjectSpaceVertex& v : mesh.vertices) v.texcoord.x = 1 - v.texcoord.x;
    MeshInstance square = instanceOf(mesh, Mat4d::identity(), ShadingModel::MetallicRoughness);
    square.material.metallicFactor = 0;
    square.material.roughnessFactor = 1;
    square.material.normalTexture = constantTexture(texel);
    s.instances.push_back(square);
    s.lights.push_back(directionalLight(-mirrored, 1));
    Vec3d expected = referenceBrdf({1, 1, 1}, 0, 1, mirrored, {0, 0, 1}, mirrored);
    EXPECT_NEAR(renderedPixel(s, 32, 32).x, expected.x, 1e-4);
}

// Emission only: with no light at all (--lights none) a black material shows exactly its
// emissive factor × KHR_materials_emissive_strength, whatever its metalness and roughness.
TEST(AnalyticShading, EmissiveOnlyEqualsItsFactor) {
    Scene s = orthographicScene(16, 1.5);
    MeshInstance square = instanceOf(flatSquare(false), Mat4d::identity(), ShadingModel::MetallicRoughness);
    square.material.baseColorFactor = {0, 0, 0, 1};
    square.material.metallicFactor = 0.3f;
    square.material.roughnessFactor = 0.7f;
    square.material.emissiveFactor = Vec3f{0.25f, 0.5f, 0.75f} * 2.0f;  // strength 2 folded in
    s.instances.push_back(square);
    Vec4f got = renderedPixel(s, 8, 8, LightSelection::None);
    EXPECT_EQ(got.x, 0.5f);
    EXPECT_EQ(got.y, 1.0f);
    EXPECT_EQ(got.z, 1.5f);
}

// Double-sided back faces are lit with the flipped normal (§3.9.5): the square turned away
// from the camera, lit from the camera's side, looks as its front does.
TEST(AnalyticShading, DoubleSidedBackFaceIsLitWithTheFlippedNormal) {
    Scene s = orthographicScene(16, 1.5);
    MeshInstance square = instanceOf(flatSquare(false), rotateY(kPi), ShadingModel::MetallicRoughness);
    square.material.doubleSided = true;
    square.material.metallicFactor = 0;
    square.material.roughnessFactor = 1;
    s.instances.push_back(square);
    s.lights.push_back(directionalLight({0, 0, -1}, 1));
    Vec3d expected = referenceBrdf({1, 1, 1}, 0, 1, {0, 0, 1}, {0, 0, 1}, {0, 0, 1});
    EXPECT_NEAR(renderedPixel(s, 8, 8).x, expected.x, 1e-5);
}
