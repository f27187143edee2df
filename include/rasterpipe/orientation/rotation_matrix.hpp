// Rotation matrices (RM): the 3×3 orthonormal matrix with determinant +1, standalone and as
// the upper-left 3×3 of a 4×4 TM (Parent, ch. 2, "Rotation Matrices", "Making a RM from
// transformed unit coordinate system (TUCS)").
//
// Implements: the rotation about coordinate axis 0/1/2 (the notes' Rx, Ry, Rz, from
// math/transforms.hpp) in radians or from a cosine/sine pair, the orthonormality error, the
// is-a-rotation test, RM ↔ TM, and the RM whose columns are a transformed unit coordinate
// system.
// Does not implement: orthonormalization (orthonormalize.hpp), angles (fixed_angles.hpp …).
#pragma once

#include <algorithm>
#include <cmath>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/degree_trig.hpp>

namespace rasterpipe {

// The rotation about coordinate axis `axis` (0 = x, 1 = y, 2 = z) by `angle` radians:
// exactly rotationX3 / rotationY3 / rotationZ3.
template <typename T>
Mat3<T> axisRotation(int axis, T angle) {
    if (axis == 0) return rotationX3(angle);
    if (axis == 1) return rotationY3(angle);
    return rotationZ3(angle);
}

// The same matrix from a precomputed cosine and sine (the notes' entries, laid out as in
// math/transforms.hpp); used with cosSinDegrees so that multiples of 90° are exact.
template <typename T>
Mat3<T> axisRotation(int axis, CosSin<T> cs) {
    T c = cs.cos, s = cs.sin;
    if (axis == 0) return Mat3<T>::fromRows({1, 0, 0}, {0, c, -s}, {0, s, c});
    if (axis == 1) return Mat3<T>::fromRows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
    return Mat3<T>::fromRows({c, -s, 0}, {s, c, 0}, {0, 0, 1});
}

// max |(MᵀM − I)ᵢⱼ|: 0 for an exactly orthonormal matrix.
template <typename T>
T orthonormalityError(const Mat3<T>& m) {
    Mat3<T> e = m.transposed() * m - Mat3<T>::identity();
    T worst = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(e(r, c)));
    return worst;
}

template <typename T>
bool isFiniteMatrix(const Mat3<T>& m) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(m(r, c))) return false;
    return true;
}

// A rotation: finite, orthonormal to `tolerance` and not a reflection (det > 0).
template <typename T>
bool isRotationMatrix(const Mat3<T>& m, T tolerance) {
    return isFiniteMatrix(m) && orthonormalityError(m) <= tolerance && m.determinant() > T(0);
}

// The RM as the upper-left of a TM (no translation), and back.
template <typename T>
Mat4<T> rotationToTransformationMatrix(const Mat3<T>& rotation) { return Mat4<T>::fromMat3(rotation); }
template <typename T>
Mat3<T> rotationOfTransformationMatrix(const Mat4<T>& tm) { return tm.upperLeft3x3(); }

// Parent, ch. 2, "Making a RM from transformed unit coordinate system": the columns of the
// RM are the images of the unit x, y and z axes. The caller passes an orthonormal,
// right-handed triple (orthonormalize.hpp repairs a nearly orthonormal one).
template <typename T>
Mat3<T> rotationFromTransformedUnitCoordinateSystem(Vec3<T> xAxisImage, Vec3<T> yAxisImage,
                                                    Vec3<T> zAxisImage) {
    return Mat3<T>::fromColumns(xAxisImage, yAxisImage, zAxisImage);
}

}  // namespace rasterpipe
