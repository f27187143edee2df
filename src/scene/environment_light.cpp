// Prefiltering of an equirectangular environment (environment_light.hpp): the pyramid, the
// spherical-harmonic irradiance and the GGX levels.
#include <rasterpipe/scene/environment_light.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <rasterpipe/parallel/parallel_for.hpp>

#include "shaders-cpu/metallic_roughness_brdf.hpp"
#include "src/scene/low_discrepancy.hpp"

namespace rasterpipe {

namespace {

constexpr double kPiD = std::numbers::pi;
constexpr int kPyramidWidth = 512;       // level 0 of the pyramid is at most this wide
constexpr int kPyramidSmallestWidth = 8;
constexpr int kPrefilterSamples = 64;    // GGX samples per prefiltered texel
constexpr int kLevelOneWidth = 128;      // prefiltered level 1; halved per level, ≥ 32 wide

// The unit direction at the centre of texel (x, y) of a w × h equirectangular image.
Vec3f texelDirection(int x, int y, int w, int h) {
    double phi = (x + 0.5) / w * 2 * kPiD - kPiD;  // atan2(d.x, −d.z)
    double theta = (y + 0.5) / h * kPiD;
    double s = std::sin(theta);
    return {static_cast<float>(s * std::sin(phi)), static_cast<float>(std::cos(theta)), static_cast<float>(-s * std::cos(phi))};
}

EnvironmentImage halve(const EnvironmentImage& image) {
    EnvironmentImage out;
    out.width = std::max(1, image.width / 2);
    out.height = std::max(1, image.height / 2);
    out.texels.resize(static_cast<std::size_t>(out.width) * out.height);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            Vec3f sum{0, 0, 0};
            int n = 0;
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 2; ++i) {
                    int sx = std::min(2 * x + i, image.width - 1), sy = std::min(2 * y + j, image.height - 1);
                    sum += image.at(sx, sy);
                    ++n;
                }
            out.texels[static_cast<std::size_t>(y) * out.width + x] = sum / static_cast<float>(n);
        }
    }
    return out;
}

// The image resampled to w × h by looking it up at each texel's direction (area-averaged
// first when it is larger, by halving, so that no texel is skipped).
EnvironmentImage resampled(const EnvironmentImage& source, int w, int h) {
    EnvironmentImage image = source;
    while (image.width >= 2 * w && image.height >= 2) image = halve(image);
    if (image.width == w && image.height == h) return image;
    EnvironmentImage out;
    out.width = w;
    out.height = h;
    out.texels.resize(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) out.texels[static_cast<std::size_t>(y) * w + x] = sampleEquirectangular(image, texelDirection(x, y, w, h));
    return out;
}

// Trilinear lookup in the pyramid at fractional level `lod` (0 = finest).
Vec3f samplePyramid(const std::vector<EnvironmentImage>& pyramid, Vec3f d, float lod) {
    lod = std::clamp(lod, 0.0f, static_cast<float>(pyramid.size() - 1));
    int lo = static_cast<int>(lod);
    int hi = std::min(lo + 1, static_cast<int>(pyramid.size()) - 1);
    float t = lod - static_cast<float>(lo);
    Vec3f a = sampleEquirectangular(pyramid[static_cast<std::size_t>(lo)], d);
    if (t == 0 || hi == lo) return a;
    Vec3f b = sampleEquirectangular(pyramid[static_cast<std::size_t>(hi)], d);
    return a * (1 - t) + b * t;
}

// An orthonormal frame (t, b) around unit n.
void frameAround(Vec3f n, Vec3f& t, Vec3f& b) {
    Vec3f a = std::abs(n.y) < 0.999f ? Vec3f{0, 1, 0} : Vec3f{1, 0, 0};
    t = normalize(cross(a, n));
    b = cross(n, t);
}

// Radiance about r prefiltered with GGX of `alpha`, N = V = R (Karis 2013, with Křivánek &
// Colbert's choice of the source level per sample: the level whose texel covers the
// sample's solid angle).
Vec3f prefilterAt(const std::vector<EnvironmentImage>& pyramid, Vec3f r, float alpha) {
    Vec3f t, b;
    frameAround(r, t, b);
    const EnvironmentImage& finest = pyramid.front();
    const double texelSolidAngle = 4 * kPiD / (static_cast<double>(finest.width) * finest.height);
    Vec3f sum{0, 0, 0};
    float weight = 0;
    for (int i = 0; i < kPrefilterSamples; ++i) {
        Vec2f xi = hammersley(i, kPrefilterSamples);
        Vec3f h = ggxHalfVector(xi, alpha);  // tangent space, z along r
        Vec3f hw = t * h.x + b * h.y + r * h.z;
        Vec3f l = hw * (2 * dot(r, hw)) - r;
        float nDotL = dot(r, l);
        if (nDotL <= 0) continue;
        // pdf(l) = D · (N·H) / (4 V·H) = D / 4 when N = V.
        double pdf = ggxDistribution(h.z, alpha) / 4.0;
        double sampleSolidAngle = 1.0 / (kPrefilterSamples * std::max(pdf, 1e-8));
        float lod = static_cast<float>(0.5 * std::log2(sampleSolidAngle / texelSolidAngle) + 1.0);
        sum += samplePyramid(pyramid, l, lod) * nDotL;
        weight += nDotL;
    }
    return weight > 0 ? sum / weight : sampleEquirectangular(finest, r);
}

// Real spherical harmonics of order ≤ 2 at unit d (Ramamoorthi & Hanrahan 2001, eq. 3).
std::array<float, 9> shBasis(Vec3f d) {
    return {0.282095f,
            0.488603f * d.y, 0.488603f * d.z, 0.488603f * d.x,
            1.092548f * d.x * d.y, 1.092548f * d.y * d.z, 0.315392f * (3 * d.z * d.z - 1),
            1.092548f * d.x * d.z, 0.546274f * (d.x * d.x - d.y * d.y)};
}

}  // namespace

Vec3f sampleEquirectangular(const EnvironmentImage& image, Vec3f d) {
    double u = 0.5 + std::atan2(d.x, -d.z) / (2 * kPiD);
    double v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPiD;
    double fx = u * image.width - 0.5, fy = v * image.height - 0.5;
    int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    float tx = static_cast<float>(fx - x0), ty = static_cast<float>(fy - y0);
    auto wrapX = [&](int x) { return ((x % image.width) + image.width) % image.width; };
    auto clampY = [&](int y) { return std::clamp(y, 0, image.height - 1); };
    Vec3f a = image.at(wrapX(x0), clampY(y0)), b = image.at(wrapX(x0 + 1), clampY(y0));
    Vec3f c = image.at(wrapX(x0), clampY(y0 + 1)), e = image.at(wrapX(x0 + 1), clampY(y0 + 1));
    return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + e * tx) * ty;
}

EnvironmentLight::EnvironmentLight(const EnvironmentImage& image, float intensity, float rotationRadians)
    : intensity_(intensity), cosRotation_(std::cos(rotationRadians)), sinRotation_(std::sin(rotationRadians)) {
    int w = std::min(kPyramidWidth, std::max(2, image.width));
    pyramid_.push_back(resampled(image, w, std::max(1, w / 2)));
    while (pyramid_.back().width > kPyramidSmallestWidth) pyramid_.push_back(halve(pyramid_.back()));

    // Irradiance: project L onto the SH basis over a 64 × 32 level (solid-angle weighted), then
    // convolve with the clamped cosine: Â0 = π, Â1 = 2π/3, Â2 = π/4 (eq. 8).
    const EnvironmentImage& shSource = resampled(pyramid_.front(), 64, 32);
    std::array<Vec3f, 9> l{};
    for (int y = 0; y < shSource.height; ++y) {
        double theta0 = y * kPiD / shSource.height, theta1 = (y + 1) * kPiD / shSource.height;
        float solidAngle = static_cast<float>((std::cos(theta0) - std::cos(theta1)) * 2 * kPiD / shSource.width);
        for (int x = 0; x < shSource.width; ++x) {
            auto basis = shBasis(texelDirection(x, y, shSource.width, shSource.height));
            for (int k = 0; k < 9; ++k) l[static_cast<std::size_t>(k)] += shSource.at(x, y) * (basis[static_cast<std::size_t>(k)] * solidAngle);
        }
    }
    const float band[9] = {kPi, 2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4, kPi / 4, kPi / 4, kPi / 4, kPi / 4};
    for (int k = 0; k < 9; ++k) irradianceSh_[static_cast<std::size_t>(k)] = l[static_cast<std::size_t>(k)] * band[k];

    // Specular levels: roughness k / (levels − 1); level 0 (a mirror) is the pyramid's finest.
    prefiltered_[0] = pyramid_.front();
    for (int k = 1; k < kPrefilteredLevels; ++k) {
        float roughness = static_cast<float>(k) / (kPrefilteredLevels - 1);
        float alpha = alphaFromRoughness(roughness);
        EnvironmentImage& level = prefiltered_[static_cast<std::size_t>(k)];
        level.width = std::max(32, kLevelOneWidth >> (k - 1));
        level.height = level.width / 2;
        level.texels.resize(static_cast<std::size_t>(level.width) * level.height);
        parallelForRange(static_cast<std::size_t>(level.height), 1, [&](std::size_t begin, std::size_t end) {
            for (std::size_t y = begin; y < end; ++y)
                for (int x = 0; x < level.width; ++x)
                    level.texels[y * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(x)] =
                        prefilterAt(pyramid_, texelDirection(x, static_cast<int>(y), level.width, level.height), alpha);
        });
    }
}

Vec3f EnvironmentLight::lookDirection(Vec3f d) const {
    // The environment turned by +rotation about +Y: look up the world direction turned back.
    return {cosRotation_ * d.x - sinRotation_ * d.z, d.y, sinRotation_ * d.x + cosRotation_ * d.z};
}

Vec3f EnvironmentLight::radiance(Vec3f direction) const {
    return sampleEquirectangular(pyramid_.front(), lookDirection(direction)) * intensity_;
}

Vec3f EnvironmentLight::irradiance(Vec3f normal) const {
    auto basis = shBasis(lookDirection(normal));
    Vec3f e{0, 0, 0};
    for (int k = 0; k < 9; ++k) e += irradianceSh_[static_cast<std::size_t>(k)] * basis[static_cast<std::size_t>(k)];
    return Vec3f{std::max(e.x, 0.0f), std::max(e.y, 0.0f), std::max(e.z, 0.0f)} * intensity_;
}

Vec3f EnvironmentLight::prefilteredRadiance(Vec3f reflected, float roughness) const {
    Vec3f d = lookDirection(reflected);
    float level = std::clamp(roughness, 0.0f, 1.0f) * (kPrefilteredLevels - 1);
    int lo = std::min(static_cast<int>(level), kPrefilteredLevels - 1);
    int hi = std::min(lo + 1, kPrefilteredLevels - 1);
    float t = level - static_cast<float>(lo);
    Vec3f a = sampleEquirectangular(prefiltered_[static_cast<std::size_t>(lo)], d);
    if (hi != lo && t > 0) a = a * (1 - t) + sampleEquirectangular(prefiltered_[static_cast<std::size_t>(hi)], d) * t;
    return a * intensity_;
}

}  // namespace rasterpipe
