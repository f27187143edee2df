// Conversions between every pair of orientation representations, both ways, each through
// its most stable route (Parent, ch. 2, "Orientation Representation").
//
//   matrix  → quaternion   largest-diagonal branch (quaternion.hpp)
//   matrix  → axis-angle   via the quaternion: θ = 2 atan2(‖v‖, s) — never acos of the trace
//   matrix  → expmap       via the quaternion (exponential_map.hpp)
//   matrix  → fixed/Euler  atan2 extraction with the gimbal-lock rule (euler_angles.hpp)
//   quaternion → matrix    the corrected slide matrix (quaternion.hpp)
//   axis-angle → matrix    the notes' Â + cos θ (I − Â) + sin θ A* (axis_angle.hpp)
//   fixed/Euler → quaternion   product of per-axis quaternions (no matrix in between)
//   quaternion / axis-angle / expmap → fixed/Euler   via the matrix
// Every function here is one line composing those; the name says from and to.
// Angles are radians; the CLI's degree interface is spec.hpp.
// Does not implement: the canonical printing rules (spec.hpp).
#pragma once

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/orientation/axis_angle.hpp>
#include <rasterpipe/orientation/euler_angles.hpp>
#include <rasterpipe/orientation/exponential_map.hpp>
#include <rasterpipe/orientation/fixed_angles.hpp>
#include <rasterpipe/orientation/quaternion.hpp>

namespace rasterpipe {

// matrix ↔ axis-angle
template <typename T>
AxisAngle<T> matrixToAxisAngle(const Mat3<T>& m) { return quaternionToAxisAngle(matrixToQuaternion(m)); }

// matrix ↔ expmap
template <typename T>
Vec3<T> matrixToExpmap(const Mat3<T>& m) { return quaternionToExpmap(matrixToQuaternion(m)); }
template <typename T>
Mat3<T> expmapToMatrix(Vec3<T> rotationVector) { return quaternionToMatrix(expmapToQuaternion(rotationVector)); }

// axis-angle ↔ expmap
template <typename T>
Vec3<T> axisAngleToExpmap(const AxisAngle<T>& aa) { return quaternionToExpmap(axisAngleToQuaternion(aa)); }
template <typename T>
AxisAngle<T> expmapToAxisAngle(Vec3<T> rotationVector) {
    return quaternionToAxisAngle(expmapToQuaternion(rotationVector));
}

// quaternion ↔ fixed / Euler
template <typename T>
FixedAngles<T> quaternionToFixedAngles(const Quaternion<T>& q, AxisOrder order) {
    return matrixToFixedAngles(quaternionToMatrix(q), order);
}
template <typename T>
EulerAngles<T> quaternionToEulerAngles(const Quaternion<T>& q, AxisOrder order) {
    return matrixToEulerAngles(quaternionToMatrix(q), order);
}

// axis-angle ↔ fixed / Euler
template <typename T>
FixedAngles<T> axisAngleToFixedAngles(const AxisAngle<T>& aa, AxisOrder order) {
    return matrixToFixedAngles(axisAngleToMatrix(aa), order);
}
template <typename T>
EulerAngles<T> axisAngleToEulerAngles(const AxisAngle<T>& aa, AxisOrder order) {
    return matrixToEulerAngles(axisAngleToMatrix(aa), order);
}
template <typename T>
AxisAngle<T> fixedAnglesToAxisAngle(const FixedAngles<T>& f) { return quaternionToAxisAngle(fixedAnglesToQuaternion(f)); }
template <typename T>
AxisAngle<T> eulerAnglesToAxisAngle(const EulerAngles<T>& e) { return quaternionToAxisAngle(eulerAnglesToQuaternion(e)); }

// expmap ↔ fixed / Euler
template <typename T>
FixedAngles<T> expmapToFixedAngles(Vec3<T> rotationVector, AxisOrder order) {
    return matrixToFixedAngles(expmapToMatrix(rotationVector), order);
}
template <typename T>
EulerAngles<T> expmapToEulerAngles(Vec3<T> rotationVector, AxisOrder order) {
    return matrixToEulerAngles(expmapToMatrix(rotationVector), order);
}
template <typename T>
Vec3<T> fixedAnglesToExpmap(const FixedAngles<T>& f) { return quaternionToExpmap(fixedAnglesToQuaternion(f)); }
template <typename T>
Vec3<T> eulerAnglesToExpmap(const EulerAngles<T>& e) { return quaternionToExpmap(eulerAnglesToQuaternion(e)); }

// fixed ↔ Euler in a chosen order (the same order or any other): through the matrix.
template <typename T>
EulerAngles<T> fixedToEulerAngles(const FixedAngles<T>& f, AxisOrder eulerOrder) {
    return matrixToEulerAngles(fixedAnglesToMatrix(f), eulerOrder);
}
template <typename T>
FixedAngles<T> eulerToFixedAngles(const EulerAngles<T>& e, AxisOrder fixedOrder) {
    return matrixToFixedAngles(eulerAnglesToMatrix(e), fixedOrder);
}

}  // namespace rasterpipe
