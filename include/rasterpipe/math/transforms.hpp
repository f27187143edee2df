// The basic transformation matrices of Parent, ch. 2 ("Basic transformations (TMs)",
// "Rotation Matrices"), plus look-at, projections and the viewport map.
//
// All angles here are radians (the user interface converts from degrees, see angles.hpp).
// All matrices act on column vectors, P' = M · P, in a right-handed coordinate system.
//
// Implements: translate, non-uniform scale, rotate about x / y / z (the notes' matrices
// verbatim), rotate about an arbitrary axis (the notes' axis-angle formula), shear, look-at
// (camera world transform and its inverse, the view matrix), perspective with finite and
// infinite far plane, orthographic, viewport (NDC → screen).
// Does not implement: oblique projections, reversed-Z.
#pragma once

#include <cmath>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

template <typename T>
constexpr Mat4<T> translate(Vec3<T> t) {
    Mat4<T> r = Mat4<T>::identity();
    r.m[0][3] = t.x;
    r.m[1][3] = t.y;
    r.m[2][3] = t.z;
    return r;
}

template <typename T>
constexpr Mat4<T> scale(Vec3<T> s) {
    Mat4<T> r = Mat4<T>::identity();
    r.m[0][0] = s.x;
    r.m[1][1] = s.y;
    r.m[2][2] = s.z;
    return r;
}

// Rx(α) of the notes: [1 0 0; 0 cos −sin; 0 sin cos].
template <typename T>
Mat3<T> rotationX3(T alpha) {
    T c = std::cos(alpha), s = std::sin(alpha);
    return Mat3<T>::fromRows({1, 0, 0}, {0, c, -s}, {0, s, c});
}

// Ry(β) of the notes: [cos 0 sin; 0 1 0; −sin 0 cos].
template <typename T>
Mat3<T> rotationY3(T beta) {
    T c = std::cos(beta), s = std::sin(beta);
    return Mat3<T>::fromRows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
}

// Rz(γ) of the notes: [cos −sin 0; sin cos 0; 0 0 1].
template <typename T>
Mat3<T> rotationZ3(T gamma) {
    T c = std::cos(gamma), s = std::sin(gamma);
    return Mat3<T>::fromRows({c, -s, 0}, {s, c, 0}, {0, 0, 1});
}

// Rot(θ, A) = Â + cos θ (I − Â) + sin θ A*   (Parent, ch. 2, "Axis-angle to rotation
// matrix"), with Â = A Aᵀ and A* the cross-product matrix of A. The axis is normalised
// here; a zero axis yields the identity.
template <typename T>
Mat3<T> rotationAxisAngle3(Vec3<T> axis, T theta) {
    T len = length(axis);
    if (!(len > T(0))) return Mat3<T>::identity();
    Vec3<T> a = axis / len;
    Mat3<T> aHat = Mat3<T>::fromRows({a.x * a.x, a.x * a.y, a.x * a.z}, {a.y * a.x, a.y * a.y, a.y * a.z},
                                     {a.z * a.x, a.z * a.y, a.z * a.z});
    Mat3<T> aStar = Mat3<T>::fromRows({0, -a.z, a.y}, {a.z, 0, -a.x}, {-a.y, a.x, 0});
    return aHat + (Mat3<T>::identity() - aHat) * std::cos(theta) + aStar * std::sin(theta);
}

template <typename T>
Mat4<T> rotateX(T alpha) { return Mat4<T>::fromMat3(rotationX3(alpha)); }
template <typename T>
Mat4<T> rotateY(T beta) { return Mat4<T>::fromMat3(rotationY3(beta)); }
template <typename T>
Mat4<T> rotateZ(T gamma) { return Mat4<T>::fromMat3(rotationZ3(gamma)); }
template <typename T>
Mat4<T> rotateAxisAngle(Vec3<T> axis, T theta) { return Mat4<T>::fromMat3(rotationAxisAngle3(axis, theta)); }

// Shear: x' = x + xy·y + xz·z, y' = y + yx·x + yz·z, z' = z + zx·x + zy·y.
template <typename T>
constexpr Mat4<T> shear(T xy, T xz, T yx, T yz, T zx, T zy) {
    Mat4<T> r = Mat4<T>::identity();
    r.m[0][1] = xy;
    r.m[0][2] = xz;
    r.m[1][0] = yx;
    r.m[1][2] = yz;
    r.m[2][0] = zx;
    r.m[2][1] = zy;
    return r;
}

// The camera's world transform for an eye at `eye` looking at `target`: its columns are the
// camera's right (x), up (y) and backward (z) axes and its position. A right-handed camera
// looks down its own −z (OpenGL and glTF convention). Returns identity rotation when the
// view direction is degenerate or parallel to `up`; the scene loader rejects those first.
template <typename T>
Mat4<T> lookAtCameraToWorld(Vec3<T> eye, Vec3<T> target, Vec3<T> up) {
    Vec3<T> back = normalize(eye - target);
    Vec3<T> right = normalize(cross(up, back));
    Vec3<T> trueUp = cross(back, right);
    Mat4<T> r = Mat4<T>::identity();
    for (int i = 0; i < 3; ++i) {
        r.m[i][0] = right[i];
        r.m[i][1] = trueUp[i];
        r.m[i][2] = back[i];
        r.m[i][3] = eye[i];
    }
    return r;
}

// The view matrix (world → eye), the rigid inverse of the camera's world transform.
template <typename T>
Mat4<T> lookAt(Vec3<T> eye, Vec3<T> target, Vec3<T> up) {
    return lookAtCameraToWorld(eye, target, up).rigidInverse();
}

// Perspective projection, eye → clip, OpenGL convention (also glTF 2.0 §3.10.3.1): the eye
// looks down −z, clip w = −z_eye, and after the divide the near plane maps to NDC z = −1 and
// the far plane to +1. `fovY` is the full vertical field of view.
template <typename T>
Mat4<T> perspective(T fovY, T aspect, T near, T far) {
    T f = T(1) / std::tan(fovY / T(2));
    Mat4<T> r;
    r.m[0][0] = f / aspect;
    r.m[1][1] = f;
    r.m[2][2] = (far + near) / (near - far);
    r.m[2][3] = T(2) * far * near / (near - far);
    r.m[3][2] = T(-1);
    return r;
}

// The limit of perspective() as far → ∞ (glTF 2.0 §3.10.3.1, "infinite projection"):
// row 3 becomes (0 0 −1 −2n), so the far clip plane z ≤ w is never violated.
template <typename T>
Mat4<T> perspectiveInfinite(T fovY, T aspect, T near) {
    T f = T(1) / std::tan(fovY / T(2));
    Mat4<T> r;
    r.m[0][0] = f / aspect;
    r.m[1][1] = f;
    r.m[2][2] = T(-1);
    r.m[2][3] = T(-2) * near;
    r.m[3][2] = T(-1);
    return r;
}

// Orthographic projection of the box [left, right] × [bottom, top] × [−near, −far] (eye
// space) onto the NDC cube; w stays 1, so the perspective divide is the identity.
template <typename T>
constexpr Mat4<T> orthographic(T left, T right, T bottom, T top, T near, T far) {
    Mat4<T> r = Mat4<T>::identity();
    r.m[0][0] = T(2) / (right - left);
    r.m[1][1] = T(2) / (top - bottom);
    r.m[2][2] = T(-2) / (far - near);
    r.m[0][3] = -(right + left) / (right - left);
    r.m[1][3] = -(top + bottom) / (top - bottom);
    r.m[2][3] = -(far + near) / (far - near);
    return r;
}

// NDC → screen ("image → screen: 2D map to screen coordinates"): x from [−1, 1] to
// [0, width], y from [−1, 1] to [height, 0] so that row 0 is the top of the image, z from
// [−1, 1] to depth [0, 1]. Pixel (i, j) has its centre at (i + 0.5, j + 0.5).
template <typename T>
constexpr Mat4<T> viewport(T width, T height) {
    Mat4<T> r = Mat4<T>::identity();
    r.m[0][0] = width / T(2);
    r.m[0][3] = width / T(2);
    r.m[1][1] = -height / T(2);
    r.m[1][3] = height / T(2);
    r.m[2][2] = T(0.5);
    r.m[2][3] = T(0.5);
    return r;
}

}  // namespace rasterpipe
