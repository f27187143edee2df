// Quaternions [s, v], scalar first (Parent, ch. 2, "Quaternion", "Quaternion Arithmetic",
// "Quaternion Geometric Operations", "Unit Quaternion Conversions").
//
// Implements: addition, multiplication q1 q2 = [s1 s2 − v1·v2, s2 v1 + s1 v2 + v1 × v2],
// inner product, length, inverse [s, −v] / ‖q‖², unit q / ‖q‖, the vector form [0, v], the
// rotation v' = q v q⁻¹ (literally, as a quaternion product), the quaternion of an
// axis-angle pair, quaternion ↔ rotation matrix, and the canonical sign of a rotation's
// quaternion.
//
// The notes' "Unit Quaternion Conversions" matrix is symmetric and therefore wrong: entries
// (0,2), (1,0) and (2,1) need "+" where the slide has "−" (derivation in docs/orientation.md,
// proof by test in tests/orientation/test_quaternion.cpp). quaternionToMatrix uses the
// corrected matrix. The slide's θ = 2 cos⁻¹(s) loses half the digits near θ = 0; the angle
// here is 2 atan2(‖v‖, s) (axis_angle.hpp).
// Does not implement: exp / log and slerp (exponential_map.hpp, interpolation.hpp).
#pragma once

#include <algorithm>
#include <cmath>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

template <typename T>
struct Quaternion {
    T s = T(1);     // scalar part
    Vec3<T> v{};    // vector part

    constexpr Quaternion() = default;  // the identity [1, (0 0 0)]
    constexpr Quaternion(T s_, Vec3<T> v_) : s(s_), v(v_) {}
    constexpr Quaternion(T s_, T x, T y, T z) : s(s_), v(x, y, z) {}
    template <typename U>
    constexpr explicit Quaternion(const Quaternion<U>& other)
        : s(static_cast<T>(other.s)), v(static_cast<Vec3<T>>(other.v)) {}

    static constexpr Quaternion identity() { return {}; }
    // "Quaternion Representation: Vector [0 v]".
    static constexpr Quaternion fromVector(Vec3<T> vector) { return {T(0), vector}; }

    friend constexpr Quaternion operator+(const Quaternion& a, const Quaternion& b) {
        return {a.s + b.s, a.v + b.v};
    }
    friend constexpr Quaternion operator-(const Quaternion& a, const Quaternion& b) {
        return {a.s - b.s, a.v - b.v};
    }
    friend constexpr Quaternion operator-(const Quaternion& a) { return {-a.s, -a.v}; }
    friend constexpr Quaternion operator*(const Quaternion& a, T k) { return {a.s * k, a.v * k}; }
    friend constexpr Quaternion operator*(T k, const Quaternion& a) { return {a.s * k, a.v * k}; }
    friend constexpr Quaternion operator/(const Quaternion& a, T k) { return {a.s / k, a.v / k}; }
    // q1 q2 = [s1 s2 − v1·v2, s2 v1 + s1 v2 + v1 × v2]; Rot_{q1 q2} applies q2 first.
    friend constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
        return {a.s * b.s - dot(a.v, b.v), b.s * a.v + a.s * b.v + cross(a.v, b.v)};
    }
    friend constexpr bool operator==(const Quaternion& a, const Quaternion& b) {
        return a.s == b.s && a.v == b.v;
    }
};

using Quaternionf = Quaternion<float>;
using Quaterniond = Quaternion<double>;

// Inner product q1 · q2 = s1 s2 + v1 · v2.
template <typename T>
constexpr T dot(const Quaternion<T>& a, const Quaternion<T>& b) { return a.s * b.s + dot(a.v, b.v); }

template <typename T>
constexpr T lengthSquared(const Quaternion<T>& q) { return dot(q, q); }

// ‖q‖ = sqrt(q · q), by hypot-style scaling so that huge or tiny quaternions do not
// overflow or underflow.
template <typename T>
T length(const Quaternion<T>& q) {
    T big = std::max(std::max(std::abs(q.s), std::abs(q.v.x)), std::max(std::abs(q.v.y), std::abs(q.v.z)));
    if (!(big > T(0)) || !std::isfinite(big)) return big;
    Quaternion<T> scaled = q / big;
    return big * std::sqrt(dot(scaled, scaled));
}

// ‖v‖ without underflow or overflow (std::hypot): the generic length() of vec.hpp squares
// first, so a 1e-200 rotation vector would have length 0.
template <typename T>
T vectorLength(Vec3<T> v) { return std::hypot(v.x, v.y, v.z); }

template <typename T>
constexpr Quaternion<T> conjugate(const Quaternion<T>& q) { return {q.s, -q.v}; }

// q⁻¹ = [s, −v] / ‖q‖²; q q⁻¹ = q⁻¹ q = [1, (0 0 0)]. The zero quaternion has no inverse;
// callers reject it first (spec.hpp does).
template <typename T>
Quaternion<T> inverse(const Quaternion<T>& q) {
    T len = length(q);
    return Quaternion<T>{q.s / len / len, -q.v / len / len};
}

// Unit quaternion q̂ = q / ‖q‖ (the zero quaternion stays zero).
template <typename T>
Quaternion<T> unit(const Quaternion<T>& q) {
    T len = length(q);
    return len > T(0) ? q / len : q;
}

// v' = Rot_q(v) = q [0 v] q⁻¹, computed literally as the notes write it. Any non-zero q
// works: Rot_q = Rot_−q = Rot_kq.
template <typename T>
Vec3<T> rotate(const Quaternion<T>& q, Vec3<T> vector) {
    return (q * Quaternion<T>::fromVector(vector) * inverse(q)).v;
}

// Rot_(θ A) = [cos(θ/2), sin(θ/2) A] for a unit axis A ("Quaternion" slide).
template <typename T>
Quaternion<T> quaternionFromAxisAngle(Vec3<T> unitAxis, T angle) {
    return {std::cos(angle / T(2)), unitAxis * std::sin(angle / T(2))};
}

// The rotation matrix of a non-zero quaternion [s, (x y z)]. With k = 2 / ‖q‖² (k = 2 for a
// unit quaternion), corrected from the notes' slide:
//     [ 1 − k(y² + z²)   k(xy − sz)       k(xz + sy)     ]
//     [ k(xy + sz)       1 − k(x² + z²)   k(yz − sx)     ]
//     [ k(xz − sy)       k(yz + sx)       1 − k(x² + y²) ]
// Dividing by ‖q‖² makes Rot_kq = Rot_q hold for the matrix too.
template <typename T>
Mat3<T> quaternionToMatrix(const Quaternion<T>& q) {
    Quaternion<T> u = unit(q);
    T s = u.s, x = u.v.x, y = u.v.y, z = u.v.z;
    T k = T(2) / lengthSquared(u);
    return Mat3<T>::fromRows({T(1) - k * (y * y + z * z), k * (x * y - s * z), k * (x * z + s * y)},
                             {k * (x * y + s * z), T(1) - k * (x * x + z * z), k * (y * z - s * x)},
                             {k * (x * z - s * y), k * (y * z + s * x), T(1) - k * (x * x + y * y)});
}

// The unit quaternion of a rotation matrix by the largest-diagonal branch (Shepperd 1978):
// of 4s², 4x², 4y², 4z² (= 1 + trace, 1 + 2m00 − trace, …) take the largest, so the
// square root is of a number ≥ 1 and the division is by a number ≥ 1/2 — no cancellation
// anywhere, including at 180°. The sign is not canonical (see canonicalQuaternion).
template <typename T>
Quaternion<T> matrixToQuaternion(const Mat3<T>& m) {
    T trace = m(0, 0) + m(1, 1) + m(2, 2);
    Quaternion<T> q;
    if (trace >= m(0, 0) && trace >= m(1, 1) && trace >= m(2, 2)) {
        T s4 = T(2) * std::sqrt(T(1) + trace);  // 4s
        q = {s4 / T(4), (m(2, 1) - m(1, 2)) / s4, (m(0, 2) - m(2, 0)) / s4, (m(1, 0) - m(0, 1)) / s4};
    } else if (m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
        T x4 = T(2) * std::sqrt(T(1) + m(0, 0) - m(1, 1) - m(2, 2));  // 4x
        q = {(m(2, 1) - m(1, 2)) / x4, x4 / T(4), (m(0, 1) + m(1, 0)) / x4, (m(0, 2) + m(2, 0)) / x4};
    } else if (m(1, 1) >= m(2, 2)) {
        T y4 = T(2) * std::sqrt(T(1) - m(0, 0) + m(1, 1) - m(2, 2));  // 4y
        q = {(m(0, 2) - m(2, 0)) / y4, (m(0, 1) + m(1, 0)) / y4, y4 / T(4), (m(1, 2) + m(2, 1)) / y4};
    } else {
        T z4 = T(2) * std::sqrt(T(1) - m(0, 0) - m(1, 1) + m(2, 2));  // 4z
        q = {(m(1, 0) - m(0, 1)) / z4, (m(0, 2) + m(2, 0)) / z4, (m(1, 2) + m(2, 1)) / z4, z4 / T(4)};
    }
    return unit(q);
}

// The canonical one of the two unit quaternions ±q of a rotation: s > 0; and on the s = 0
// hemisphere (180° rotations) the first non-zero of x, y, z is positive. Signed zeros become
// +0 so that printed output never shows "-0".
template <typename T>
Quaternion<T> canonicalQuaternion(const Quaternion<T>& q) {
    Quaternion<T> u = unit(q);
    bool flip;
    if (u.s != T(0)) {
        flip = u.s < T(0);
    } else if (u.v.x != T(0)) {
        flip = u.v.x < T(0);
    } else if (u.v.y != T(0)) {
        flip = u.v.y < T(0);
    } else {
        flip = u.v.z < T(0);
    }
    if (flip) u = -u;
    return {u.s + T(0), u.v.x + T(0), u.v.y + T(0), u.v.z + T(0)};
}

}  // namespace rasterpipe
