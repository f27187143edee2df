// KHR_lights_punctual's falloff, range window and spot cone on rendered pixels, and the
// white-furnace test of the image-based lighting.
#include <gtest/gtest.h>

#include <algorithm>

#include "shaders-cpu/punctual_light.hpp"
#include "shading_test_support.hpp"

using namespace rasterpipe;
using namespace rasterpipe::shading_test;

namespace {

constexpr int kSize = 201;
constexpr double kHalf = 2.0;
constexpr double kLightHeight = 1.0;

// A large white plane at z = 0 facing the camera, Lambert-shaded (radiance = E · N·L
// exactly: the shader that shares the punctual lights with the PBR shader and has the
// simplest BRDF), under `light`.
Scene planeUnder(Light light) {
    Scene s = orthographicScene(kSize, kHalf);
    s.instances.push_back(instanceOf(makePlane(1), scale(Vec3d{8, 8, 8}) * rotateX(kPi / 2), ShadingModel::Lambert));
    s.lights.push_back(light);
    return s;
}

Light spotAbovePlane(double innerDegrees, double outerDegrees, float candela) {
    Light l;
    l.kind = Light::Kind::Spot;
    l.position = {0, 0, kLightHeight};
    l.direction = {0, 0, -1};
    l.intensity = candela;
    l.innerConeAngle = innerDegrees * kPi / 180;
    l.outerConeAngle = outerDegrees * kPi / 180;
    return l;
}

// The angle off the spot's axis of the plane point under pixel column px of the middle row.
double angleOffAxis(int px) {
    Vec2d p = pixelCentreInWorld(px, kSize / 2, kSize, kHalf);
    return std::atan2(std::hypot(p.x, p.y), kLightHeight);
}

}  // namespace

// The falloff: E = I / d² · N·L at the plane, d the distance to the point light.
TEST(PunctualLights, PointLightFallsOffWithTheInverseSquare) {
    Light l;
    l.kind = Light::Kind::Point;
    l.position = {0, 0, kLightHeight};
    l.intensity = 5;
    LinearImage image = renderScene(planeUnder(l)).framebuffer.resolve();
    for (int px : {100, 130, 160, 190}) {
        Vec2d p = pixelCentreInWorld(px, 100, kSize, kHalf);
        double d2 = p.x * p.x + p.y * p.y + kLightHeight * kLightHeight;
        double expected = 5 / d2 * (kLightHeight / std::sqrt(d2));
        EXPECT_NEAR(image.at(px, 100).x, expected, 1e-5 * std::max(1.0, expected)) << px;
    }
}

// The spot cone: full intensity inside the inner angle, nothing outside the outer angle, and
// in between the extension's saturate(cd · scale + offset)² — the edge where light ends is at
// the outer angle, to within one pixel.
TEST(PunctualLights, SpotConeEdgeIsAtTheOuterAngle) {
    const double inner = 20, outer = 35;
    LinearImage image = renderScene(planeUnder(spotAbovePlane(inner, outer, 4))).framebuffer.resolve();
    int lastLit = -1;
    for (int px = kSize / 2; px < kSize; ++px) {
        double theta = angleOffAxis(px);
        Vec2d p = pixelCentreInWorld(px, kSize / 2, kSize, kHalf);
        double d2 = p.x * p.x + p.y * p.y + kLightHeight * kLightHeight;
        double cosInner = std::cos(inner * kPi / 180), cosOuter = std::cos(outer * kPi / 180);
        double t = std::clamp((std::cos(theta) - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
        double expected = 4 / d2 * std::cos(theta) * t * t;
        EXPECT_NEAR(image.at(px, kSize / 2).x, expected, 1e-5) << "pixel " << px << ", " << theta * 180 / kPi << "°";
        if (image.at(px, kSize / 2).x > 0) lastLit = px;
    }
    // The last lit pixel lies within one pixel inside the outer angle.
    ASSERT_GT(lastLit, 0);
    EXPECT_LT(angleOffAxis(lastLit), outer * kPi / 180);
    EXPECT_GE(angleOffAxis(lastLit + 1), outer * kPi / 180);
}

// The recommended range window: max(min(1 − (d/range)⁴, 1), 0) / d².
TEST(PunctualLights, RangeWindowEndsTheLightAtItsRange) {
    EXPECT_FLOAT_EQ(rangeWindow(0.5f, 1.0f), 1 - 0.0625f);
    EXPECT_FLOAT_EQ(rangeWindow(1.0f, 1.0f), 0);
    EXPECT_FLOAT_EQ(rangeWindow(2.0f, 1.0f), 0);
    EXPECT_FLOAT_EQ(rangeWindow(1e6f, std::numeric_limits<float>::infinity()), 1);
    Light l;
    l.kind = Light::Kind::Point;
    l.position = {0, 0, kLightHeight};
    l.intensity = 5;
    l.range = 1.5;
    LinearImage image = renderScene(planeUnder(l)).framebuffer.resolve();
    for (int px : {100, 140, 180}) {
        Vec2d p = pixelCentreInWorld(px, 100, kSize, kHalf);
        double d2 = p.x * p.x + p.y * p.y + 1, d = std::sqrt(d2);
        double window = std::clamp(1 - std::pow(d / 1.5, 4), 0.0, 1.0);
        EXPECT_NEAR(image.at(px, 100).x, 5 / d2 * (1 / d) * window, 1e-5) << px;
    }
}

namespace {

std::shared_ptr<EnvironmentLight> uniformEnvironment(float radiance) {
    EnvironmentImage image;
    image.width = 32;
    image.height = 16;
    image.texels.assign(32 * 16, Vec3f{1, 1, 1} * radiance);
    return std::make_shared<EnvironmentLight>(image, 1.0f, 0.0f);
}

}  // namespace

// The white furnace: a white sphere inside a uniform environment of radiance 1. No pixel
// may exceed 1 (+1e-3: the split-sum table is a 1024-sample estimate), for metals and
// dielectrics of every roughness; a white dielectric reflects it all (its diffuse part is
// weighted by 1 − the specular albedo, docs/shading.md), within [0.99, 1.001]; a white metal
// reflects the directional albedo E(μ) = ∫ ν D cos θ dω of the spec's single-scattering
// GGX, which at the disc's centre (μ = N·V = 1) is 0.3069 for roughness 1 (α = 1) and 0.9158
// for roughness 0.5 (α = 0.25): numbers from a brute-force 400 × 800 quadrature over the
// hemisphere, not from the split-sum table; ±0.01 for the table's sampling and bilinear
// lookup.
TEST(EnvironmentLighting, WhiteFurnaceNeverExceedsOne) {
    auto environment = uniformEnvironment(1);
    for (float metallic : {0.0f, 1.0f}) {
        for (float roughness : {0.0f, 0.25f, 0.5f, 1.0f}) {
            Scene s = orthographicScene(64, 1.25);
            MeshInstance sphere = instanceOf(makeUvSphere(64, 32), scale(Vec3d{2, 2, 2}), ShadingModel::MetallicRoughness);
            sphere.material.metallicFactor = metallic;
            sphere.material.roughnessFactor = roughness;
            s.instances.push_back(sphere);
            s.environment = environment;
            LinearImage image = renderScene(s).framebuffer.resolve();
            double lowest = 1e9;
            for (int y = 0; y < 64; ++y) {
                for (int x = 0; x < 64; ++x) {
                    Vec2d p = pixelCentreInWorld(x, y, 64, 1.25);
                    if (p.x * p.x + p.y * p.y > 0.9) continue;  // inside the silhouette only
                    Vec4f c = image.at(x, y);
                    EXPECT_LE(c.x, 1.001f) << "metallic " << metallic << " roughness " << roughness;
                    lowest = std::min(lowest, static_cast<double>(c.x));
                }
            }
            if (metallic == 0) {
                EXPECT_GE(lowest, 0.99) << "roughness " << roughness;
            }
            if (metallic == 1 && (roughness == 1 || roughness == 0.5f)) {
                EXPECT_NEAR(image.at(32, 32).x, roughness == 1 ? 0.3069 : 0.9158, 0.01) << "roughness " << roughness;
            }
        }
    }
}

// Spherical-harmonic irradiance of a uniform environment is exact: E = π L.
TEST(EnvironmentLighting, IrradianceOfAUniformEnvironmentIsPiTimesItsRadiance) {
    auto environment = uniformEnvironment(2);
    for (Vec3f n : {Vec3f{0, 1, 0}, Vec3f{1, 0, 0}, normalize(Vec3f{0.3f, -0.4f, 0.8f})}) {
        Vec3f e = environment->irradiance(n);
        EXPECT_NEAR(e.x, 2 * kPi, 2 * kPi * 2e-3);  // 2e-3: the 64 × 32 quadrature of the projection
    }
}

// A sky that is bright above and black below: the irradiance of an upward surface is π L,
// of a downward one 0, of a vertical one π L / 2; order-2 SH misses this by at most ~10 %
// (the band limit; Ramamoorthi & Hanrahan report < 3 % on average, worse for a hard edge).
TEST(EnvironmentLighting, IrradianceOfAHemisphereSky) {
    EnvironmentImage image;
    image.width = 64;
    image.height = 32;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) image.texels.push_back(y < 16 ? Vec3f{1, 1, 1} : Vec3f{0, 0, 0});
    EnvironmentLight environment(image, 1, 0);
    EXPECT_NEAR(environment.irradiance({0, 1, 0}).x, kPi, 0.1 * kPi);
    EXPECT_NEAR(environment.irradiance({0, -1, 0}).x, 0, 0.1 * kPi);
    EXPECT_NEAR(environment.irradiance({1, 0, 0}).x, kPi / 2, 0.05 * kPi);
}

// The rotation turns the environment about +Y: a bright patch at −Z (the image centre) is
// seen at +X after turning it by −90°… and the radiance lookup finds it there.
TEST(EnvironmentLighting, RotationTurnsTheEnvironmentAboutY) {
    EnvironmentImage image;
    image.width = 64;
    image.height = 32;
    image.texels.assign(64 * 32, Vec3f{0, 0, 0});
    for (int y = 14; y < 18; ++y)
        for (int x = 30; x < 34; ++x) image.texels[static_cast<std::size_t>(y) * 64 + x] = {1, 1, 1};
    EnvironmentLight unturned(image, 1, 0);
    EXPECT_GT(unturned.radiance({0, 0, -1}).x, 0.9f);
    EnvironmentLight turned(image, 1, static_cast<float>(kPi / 2));
    EXPECT_LT(turned.radiance({0, 0, -1}).x, 0.01f);
    // Turned counter-clockwise seen from above (+Y), −Z goes to −X.
    EXPECT_GT(turned.radiance({-1, 0, 0}).x, 0.9f);
}
