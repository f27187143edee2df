// Vectors in 2, 3 and 4 dimensions, templated on the scalar (float or double).
//
// Column vectors throughout: a point P is transformed as P' = M · P (Parent, ch. 2,
// "Homogeneous coordinates"). A homogeneous point is Vec4 with w = 1, a direction has w = 0.
//
// Implements: component-wise arithmetic, dot, cross (3D), length, normalization, lerp.
// Does not implement: swizzles, SIMD packing (the tiled back end may add its own types).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace rasterpipe {

template <typename T>
struct Vec2 {
    T x{}, y{};

    constexpr Vec2() = default;
    constexpr Vec2(T x_, T y_) : x(x_), y(y_) {}
    template <typename U>
    constexpr explicit Vec2(const Vec2<U>& other) : x(static_cast<T>(other.x)), y(static_cast<T>(other.y)) {}

    constexpr T& operator[](std::size_t i) { return i == 0 ? x : y; }
    constexpr const T& operator[](std::size_t i) const { return i == 0 ? x : y; }

    friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
    friend constexpr Vec2 operator*(Vec2 a, T s) { return {a.x * s, a.y * s}; }
    friend constexpr Vec2 operator*(T s, Vec2 a) { return {a.x * s, a.y * s}; }
    friend constexpr Vec2 operator/(Vec2 a, T s) { return {a.x / s, a.y / s}; }
    friend constexpr bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
};

template <typename T>
struct Vec3 {
    T x{}, y{}, z{};

    constexpr Vec3() = default;
    constexpr Vec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
    template <typename U>
    constexpr explicit Vec3(const Vec3<U>& other)
        : x(static_cast<T>(other.x)), y(static_cast<T>(other.y)), z(static_cast<T>(other.z)) {}

    constexpr T& operator[](std::size_t i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr const T& operator[](std::size_t i) const { return i == 0 ? x : (i == 1 ? y : z); }

    friend constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
    friend constexpr Vec3 operator*(Vec3 a, T s) { return {a.x * s, a.y * s, a.z * s}; }
    friend constexpr Vec3 operator*(T s, Vec3 a) { return {a.x * s, a.y * s, a.z * s}; }
    friend constexpr Vec3 operator/(Vec3 a, T s) { return {a.x / s, a.y / s, a.z / s}; }
    friend constexpr bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
    constexpr Vec3& operator+=(Vec3 b) { return *this = *this + b; }
    constexpr Vec3& operator-=(Vec3 b) { return *this = *this - b; }
    constexpr Vec3& operator*=(T s) { return *this = *this * s; }
};

template <typename T>
struct Vec4 {
    T x{}, y{}, z{}, w{};

    constexpr Vec4() = default;
    constexpr Vec4(T x_, T y_, T z_, T w_) : x(x_), y(y_), z(z_), w(w_) {}
    constexpr Vec4(Vec3<T> v, T w_) : x(v.x), y(v.y), z(v.z), w(w_) {}
    template <typename U>
    constexpr explicit Vec4(const Vec4<U>& other)
        : x(static_cast<T>(other.x)), y(static_cast<T>(other.y)), z(static_cast<T>(other.z)),
          w(static_cast<T>(other.w)) {}

    constexpr T& operator[](std::size_t i) { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
    constexpr const T& operator[](std::size_t i) const {
        return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
    }
    constexpr Vec3<T> xyz() const { return {x, y, z}; }

    friend constexpr Vec4 operator+(Vec4 a, Vec4 b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
    friend constexpr Vec4 operator-(Vec4 a, Vec4 b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
    friend constexpr Vec4 operator*(Vec4 a, T s) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }
    friend constexpr Vec4 operator*(T s, Vec4 a) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }
    friend constexpr Vec4 operator/(Vec4 a, T s) { return {a.x / s, a.y / s, a.z / s, a.w / s}; }
    friend constexpr bool operator==(Vec4 a, Vec4 b) {
        return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
    }
};

template <typename T>
constexpr T dot(Vec2<T> a, Vec2<T> b) { return a.x * b.x + a.y * b.y; }
template <typename T>
constexpr T dot(Vec3<T> a, Vec3<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <typename T>
constexpr T dot(Vec4<T> a, Vec4<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }

// Right-hand rule cross product; in a left-handed scene the same numbers are interpreted
// with the left hand, which is why handedness is resolved once at scene load (see scene/).
template <typename T>
constexpr Vec3<T> cross(Vec3<T> a, Vec3<T> b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// 2D cross product (z of the 3D cross): twice the signed area of the triangle (0, a, b).
template <typename T>
constexpr T cross(Vec2<T> a, Vec2<T> b) { return a.x * b.y - a.y * b.x; }

template <typename T>
constexpr T maxAbsComponent(Vec2<T> v) { return std::max(std::abs(v.x), std::abs(v.y)); }
template <typename T>
constexpr T maxAbsComponent(Vec3<T> v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }
template <typename T>
constexpr T maxAbsComponent(Vec4<T> v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z), std::abs(v.w)});
}

// |v|. The plain √(v·v) squares first, which underflows to 0 below about 1e-154 (double;
// 1e-19 in float) and overflows above 1e154; those rare cases are rescaled by the largest
// component first, so tiny rotation axes keep their direction (as std::hypot would, at a
// fraction of its cost in the common case).
template <typename V>
auto length(V v) {
    using T = decltype(v.x);
    T squared = dot(v, v);
    if (squared >= std::numeric_limits<T>::min() && squared <= std::numeric_limits<T>::max()) return std::sqrt(squared);
    T largest = maxAbsComponent(v);
    if (largest == T(0) || !std::isfinite(largest)) return largest;
    V scaled = v / largest;
    return largest * std::sqrt(dot(scaled, scaled));
}

template <typename V>
auto lengthSquared(V v) { return dot(v, v); }

// Returns v / |v|; the zero vector stays zero rather than becoming NaN, so callers that
// must reject degenerate input check the length themselves.
template <typename V>
V normalize(V v) {
    auto len = length(v);
    return len > 0 ? v / len : v;
}

template <typename V, typename T>
constexpr V lerp(V a, V b, T t) { return a + (b - a) * t; }

using Vec2f = Vec2<float>;
using Vec2d = Vec2<double>;
using Vec3f = Vec3<float>;
using Vec3d = Vec3<double>;
using Vec4f = Vec4<float>;
using Vec4d = Vec4<double>;

}  // namespace rasterpipe
