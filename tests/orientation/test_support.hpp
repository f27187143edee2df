// Shared helpers of the orientation tests: seeded random rotations and matrix distances.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/orientation/axis_angle.hpp>
#include <rasterpipe/orientation/quaternion.hpp>

namespace rasterpipe::testing {

// Every random test is seeded: a failure reproduces.
inline constexpr std::uint64_t kSeed = 0x5eed2026;

template <typename T>
T maxDifference(const Mat3<T>& a, const Mat3<T>& b) {
    T worst = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a(r, c) - b(r, c)));
    return worst;
}

template <typename T>
T maxDifference(Vec3<T> a, Vec3<T> b) {
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

// The rotation angle between two orientations.
inline double angleBetween(const Quaterniond& a, const Quaterniond& b) { return quaternionToAxisAngle(b * inverse(a)).angle; }

class RandomRotations {
public:
    explicit RandomRotations(std::uint64_t seed = kSeed) : engine_(seed) {}

    // Uniform on SO(3): a normalized 4D Gaussian (Shoemake 1992).
    Quaterniond quaternion() {
        Quaterniond q;
        do {
            q = {normal_(engine_), normal_(engine_), normal_(engine_), normal_(engine_)};
        } while (length(q) < 1e-3);
        return unit(q);
    }
    Vec3d unitVector() {
        Vec3d v;
        do {
            v = {normal_(engine_), normal_(engine_), normal_(engine_)};
        } while (length(v) < 1e-3);
        return normalize(v);
    }
    double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(engine_); }
    std::mt19937_64& engine() { return engine_; }

private:
    std::mt19937_64 engine_;
    std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace rasterpipe::testing
