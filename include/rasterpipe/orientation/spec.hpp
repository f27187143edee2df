// Orientation specs: the text and JSON forms in which users write a rotation, shared by
// `rasterpipe orient` and the scene loader. Degrees at this interface, radians inside.
//
//   SPEC := matrix:m00,m01,m02,m10,m11,m12,m20,m21,m22   row-major, P' = R P
//         | quat:s,x,y,z                                 any non-zero length; normalized
//         | axis-angle:deg,ax,ay,az                      any non-zero axis; normalized
//         | expmap:vx,vy,vz                              radians · unit axis
//         | fixed-ORDER:a,b,c | euler-ORDER:a,b,c        degrees; ORDER one of the twelve
//   REPR := matrix | quat | axis-angle | expmap | fixed-ORDER | euler-ORDER
//
// Numbers may have surrounding spaces; NaN and infinities are rejected. A matrix must be a
// rotation: determinant > 0 and max |RᵀR − I| ≤ kMatrixOrthonormalityTolerance (1e-6). An
// accepted matrix is replaced by its nearest rotation (polar factor) so that every output
// describes one exact rotation.
//
// Canonical output values (representationValues), degrees where angles are:
//   matrix      9 numbers, row-major
//   quat        [s, x, y, z], unit, s ≥ 0; if s = 0 the first non-zero of x, y, z is > 0
//   axis-angle  [deg, ax, ay, az], deg ∈ [0, 180], unit axis; a 180° axis follows the quat
//               rule (first non-zero component > 0); the identity is [0, 1, 0, 0]
//   expmap      θ·A radians with ‖·‖ ≤ π, sign as the quat at 180°
//   fixed/euler middle angle ∈ [−90, 90] (three-axis orders) or [0, 180] (repeated-axis),
//               the others in (−180, 180]; at gimbal lock the first Euler angle / last
//               fixed angle is 0 (euler_angles.hpp)
// Zeros are printed without sign.
//
// Implements: parsing SPEC strings, representation names and JSON-scene values; building,
// composing and slerping orientations; canonical values of each representation.
// Does not implement: JSON or table printing (src/cli/command_orient.cpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/orientation/axis_order.hpp>
#include <rasterpipe/orientation/quaternion.hpp>

namespace rasterpipe {

inline constexpr double kMatrixOrthonormalityTolerance = 1e-6;

struct Representation {
    enum class Kind { Matrix, Quaternion, AxisAngle, ExpMap, Fixed, Euler };
    Kind kind = Kind::Matrix;
    AxisOrder order;  // for Fixed and Euler

    friend bool operator==(const Representation&, const Representation&) = default;
};

// "matrix", "quat", "axis-angle", "expmap", "fixed-xyz", "euler-zxz" …
std::string representationName(const Representation& representation);
// Throws InputError("", "", "unknown representation …") for anything else.
Representation parseRepresentation(std::string_view name);
// All 28: matrix, quat, axis-angle, expmap, the twelve fixed and the twelve Euler orders.
std::vector<Representation> allRepresentations();

// A rotation held both as matrix and quaternion, each computed from the user's numbers by
// the most direct formula (a quat spec is not round-tripped through a matrix, a matrix spec
// not through a quaternion).
struct Orientation {
    Mat3d matrix = Mat3d::identity();
    Quaterniond quaternion;  // unit, sign not canonical
};

// From a representation and its numbers (degrees for angles). Throws InputError("", "",
// problem) on a wrong count, NaN/Inf, zero quaternion or axis, or a non-rotation matrix.
Orientation orientationFromValues(const Representation& representation, const std::vector<double>& values);

// A SPEC split into its representation and numbers, not yet checked for count or range.
struct SpecText {
    Representation representation;
    std::vector<double> values;
};
SpecText splitSpec(std::string_view spec);

// Parses a SPEC string ("fixed-xyz:10,20,30"). Throws InputError("", "", problem).
Orientation parseOrientation(std::string_view spec);

// ---- For the scene loader -------------------------------------------------------------
// The rotation matrix of a SPEC string; throws InputError with an empty file and place and
// a problem such as "unknown axis order 'xxz' (expected one of xyz, …)".
Mat3d parseOrientationSpec(std::string_view spec);
// The rotation matrix of a JSON-scene orientation such as {"euler-xyz": [10, 20, 30]} or
// {"quat": [1, 0, 0, 0]}: the key and the array's numbers. Throws InputError as above.
Mat3d orientationMatrixFromValues(std::string_view representationName, const std::vector<double>& values);
// ----------------------------------------------------------------------------------------

// b applied first, then a: matrix A·B, quaternion a·b.
Orientation compose(const Orientation& a, const Orientation& b);
// Shortest-arc slerp from a (t = 0) to b (t = 1); t may lie outside [0, 1] (extrapolation).
Orientation slerp(const Orientation& a, const Orientation& b, double t);
// Quaternion lerp then normalize, on the shorter arc (representation_lerp.hpp).
Orientation nlerp(const Orientation& a, const Orientation& b, double t);
// The naive interpolation in `representation`: its canonical values (representationValues)
// of a and b interpolated linearly — the three angles of fixed-ORDER / euler-ORDER, the
// angle and the axis of axis-angle (the axis renormalized), the rotation vector of expmap;
// quat is nlerp. Throws InputError for matrix (a lerp of matrices is not a rotation) and for
// an axis-angle whose interpolated axis is zero.
Orientation lerpInRepresentation(const Orientation& a, const Orientation& b, double t, const Representation& representation);

// The canonical numbers of `representation` for `orientation` (rules above).
std::vector<double> representationValues(const Orientation& orientation, const Representation& representation);

}  // namespace rasterpipe
