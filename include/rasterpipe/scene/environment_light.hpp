// Image-based lighting: an environment of distant light given as an equirectangular
// (latitude-longitude) image, prefiltered for the metallic-roughness shader by the split-sum
// method (Karis 2013, "Real Shading in Unreal Engine 4").
//
// Conventions: world space, +Y up. A direction d maps to u = ½ + atan2(d.x, −d.z) / 2π,
// v = acos(d.y) / π (row 0 is straight up): the image's centre column lies along −Z, where
// glTF's default camera looks, its left edge along +Z. `rotationRadians` turns the
// environment about +Y (counter-clockwise seen from above) before it is looked up.
//
// Implements: diffuse irradiance E(n) by spherical harmonics of order 2 (9 coefficients,
// Ramamoorthi & Hanrahan 2001, "An Efficient Representation for Irradiance Environment
// Maps"); specular radiance prefiltered with the spec's GGX distribution (glTF 2.0 B.3.2) at
// kPrefilteredLevels roughness values 0, 0.2, …, 1, assuming N = V = R (the split sum's
// usual assumption), by filtered importance sampling (Křivánek & Colbert 2008), looked up
// with linear interpolation between the two nearest roughness levels; the split-sum table
// (A, B) with ∫ f_spec cos θ dω ≈ F0 · A + B for the spec's D and height-correlated ν, 32 × 32
// over (N·V, roughness), computed once per process on first use; the radiance itself (for
// a background), the built-in studio environment.
// Does not implement: parallax-corrected or local probes, multiple-scattering compensation,
// the anisotropic lobe stretching at grazing angles that N = V = R leaves out.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

// An equirectangular image of linear RGB radiance (W/sr/m² in scene terms: what a
// directional light's lux are to, 1 = a white surface lit to 1/π · π).
struct EnvironmentImage {
    int width = 0, height = 0;
    std::vector<Vec3f> texels;  // row-major, row 0 at the top (+Y)

    const Vec3f& at(int x, int y) const { return texels[static_cast<std::size_t>(y) * width + x]; }
};

inline constexpr int kPrefilteredLevels = 6;

class EnvironmentLight {
public:
    // Prefilters `image` (which must be at least 2 × 1); `intensity` scales every value.
    EnvironmentLight(const EnvironmentImage& image, float intensity, float rotationRadians);

    // The environment's radiance towards `direction` (world space, unit), as seen directly.
    Vec3f radiance(Vec3f direction) const;
    // Irradiance E(n) = ∫ L(ω) max(0, n·ω) dω at a surface of unit normal n (world space).
    Vec3f irradiance(Vec3f normal) const;
    // The GGX-prefiltered radiance about the reflected direction r for `roughness`.
    Vec3f prefilteredRadiance(Vec3f reflected, float roughness) const;

    float intensity() const { return intensity_; }

private:
    Vec3f lookDirection(Vec3f worldDirection) const;  // world → the image's own frame

    float intensity_ = 1;
    float cosRotation_ = 1, sinRotation_ = 0;
    std::vector<EnvironmentImage> pyramid_;  // the source at ≤ 512 × 256, halved down to 8 × 4
    std::array<EnvironmentImage, kPrefilteredLevels> prefiltered_;
    std::array<Vec3f, 9> irradianceSh_{};  // E's SH coefficients, Â_l folded in
};

// Bilinear lookup of an equirectangular image at unit direction d (its own frame): wraps
// around in u, clamps in v.
Vec3f sampleEquirectangular(const EnvironmentImage& image, Vec3f d);

// The split-sum table (A, B) at (N·V, roughness), bilinear between its entries.
Vec2f splitSumBrdf(float nDotV, float roughness);

// The built-in neutral studio environment (procedural, grey): a soft overhead light, a key
// softbox up and to the left of glTF's default view, a dimmer fill to the right, a grey
// floor; 256 × 128. The default lighting of metallic-roughness materials (docs/shading.md).
EnvironmentImage makeStudioEnvironment();

}  // namespace rasterpipe
