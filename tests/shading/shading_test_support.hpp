// Scenes and an independent evaluation of the spec's BRDF for the shading tests.
//
// reference formulas: written here again from glTF 2.0 Appendix B, in double precision and
// for vectors given directly, not through the shader's code (metallic_roughness_brdf.hpp).
#pragma once

#include <cmath>
#include <memory>
#include <numbers>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/primitives.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::shading_test {

inline constexpr double kPi = std::numbers::pi;

// An orthographic camera on +z looking down −z at the origin, half extents `half`.
inline Scene orthographicScene(int size, double half) {
    Scene s;
    s.width = s.height = size;
    s.samples = 1;
    s.camera.kind = ProjectionKind::Orthographic;
    s.camera.cameraToWorld = translate(Vec3d{0, 0, 10});
    s.camera.xmag = s.camera.ymag = half;
    s.camera.znear = 0.1;
    s.camera.zfar = 100;
    s.background = {0, 0, 0, 1};
    return s;
}

// The world (x, y) at the centre of pixel (px, py) of orthographicScene(size, half).
inline Vec2d pixelCentreInWorld(int px, int py, int size, double half) {
    return {((px + 0.5) / size * 2 - 1) * half, (1 - (py + 0.5) / size * 2) * half};
}

// The glTF 2.0 B.3.5 BRDF, restated in double: dielectric and metal mixed by metallic.
inline Vec3d referenceBrdf(Vec3d base, double metallic, double roughness, Vec3d n, Vec3d v, Vec3d l) {
    double alpha = roughness * roughness;
    Vec3d h = normalize(l + v);
    double nh = dot(n, h), nl = std::abs(dot(n, l)), nv = std::abs(dot(n, v)), vh = std::abs(dot(v, h));
    double a2 = alpha * alpha;
    double d = nh > 0 ? a2 / (kPi * std::pow(nh * nh * (a2 - 1) + 1, 2)) : 0;
    double vis = (dot(h, l) > 0 && dot(h, v) > 0)
                     ? 1 / (2 * (nv * std::sqrt(a2 + (1 - a2) * nl * nl) + nl * std::sqrt(a2 + (1 - a2) * nv * nv)))
                     : 0;
    double specular = vis * d;
    double w = std::pow(1 - vh, 5);
    double fd = 0.04 + 0.96 * w;
    Vec3d out;
    for (int c = 0; c < 3; ++c) {
        double dielectric = (1 - fd) * base[c] / kPi + fd * specular;
        double metal = (base[c] + (1 - base[c]) * w) * specular;
        out[c] = (1 - metallic) * dielectric + metallic * metal;
    }
    return out;
}

inline MeshInstance instanceOf(ObjectSpaceMesh mesh, Mat4d model, ShadingModel shading) {
    MeshInstance i;
    i.mesh = std::make_shared<ObjectSpaceMesh>(std::move(mesh));
    i.modelToWorld = model;
    i.material.shading = shading;
    return i;
}

inline Light directionalLight(Vec3d travelling, float lux) {
    Light l;
    l.kind = Light::Kind::Directional;
    l.direction = normalize(travelling);
    l.intensity = lux;
    return l;
}

inline Vec4f renderedPixel(const Scene& scene, int x, int y, LightSelection lights = LightSelection::File) {
    RenderOptions options;
    options.lights = lights;
    return renderScene(scene, options).framebuffer.resolve().at(x, y);
}

}  // namespace rasterpipe::shading_test
