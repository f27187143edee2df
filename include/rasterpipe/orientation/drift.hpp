// Accumulated round-off error of incremental rotation (Parent, ch. 2, "Error
// considerations: Accumulated round-off error — transform world data by delta RM; update RM
// by delta RM, apply to object data; update angle, form RM, apply to object data;
// orthonormalization").
//
// measureDrift runs one of the notes' three strategies for N steps of a rotation by a fixed
// delta angle about a fixed axis, in float or double, and reports how far the result is from
// the exact rotation by N · delta:
//  * TransformData: the world data (the eight corners of a cube and the three unit axes,
//    the "transformed unit coordinate system") are multiplied by the delta RM every step.
//    Orthonormalized variant: every step the carried unit axes are orthonormalized (cross
//    products, orthonormalize.hpp) and the data are corrected by the same linear map
//    (orthonormalized frame × frame⁻¹) — the only RM this strategy has.
//  * UpdateMatrix: the RM is multiplied by the delta RM every step and applied to the
//    original object data. Orthonormalized variant: the RM is orthonormalized every step.
//  * UpdateAngle: the angle is advanced by delta (kept in (−π, π]) and the RM rebuilt from
//    it every step; orthonormalization is applied to the rebuilt RM in that variant (it has
//    nothing to repair). The angle is one number, so it can be kept exact: by default it is
//    advanced by compensated summation (double-word TwoSum), and the wrap subtracts 2π as a two-part
//    constant. With compensatedAngle = false it is a plain `angle += delta`, which in float
//    drifts in phase (each addition rounds by up to half an ulp of π, in a repeating pattern,
//    so the errors add up linearly).
// Every incremental strategy (the first two) also drifts in phase even when orthonormalized:
// the delta RM as rounded to T is a rotation by an angle that differs from delta in the last
// bits, and N steps multiply that difference by N. Orthonormalization repairs the shape
// (orthonormality), not the accumulated angle; only UpdateAngle keeps both bounded.
// Errors: orthonormalityError of the final RM (for TransformData: of the carried unit axes),
// and the largest distance of a final cube corner from its exact position, relative to the
// corner's distance from the origin. The exact reference is computed in long double from the
// same T-rounded delta angle and axis, so the delta's own representation error is not
// counted as drift.
// Implements: measureDrift for float and double. Does not implement: timing (bench/).
#pragma once

#include <string>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

enum class UpdateStrategy { TransformData, UpdateMatrix, UpdateAngle };

std::string updateStrategyName(UpdateStrategy strategy);

struct DriftSetup {
    UpdateStrategy strategy = UpdateStrategy::UpdateMatrix;
    bool orthonormalize = false;
    int steps = 10000;
    double deltaAngleDegrees = 1.0;
    Vec3d axis{1.0, 2.0, 3.0};  // normalized by measureDrift; not a coordinate axis, so that
                                // every matrix entry carries rounding
    bool compensatedAngle = true;  // UpdateAngle only (see above)
};

struct DriftReport {
    double orthonormalityError = 0;  // max |(MᵀM − I)ᵢⱼ| after the last step
    double positionError = 0;        // max |p − p_exact| / |p_exact| over the cube's corners
};

// T is float or double (explicitly instantiated in src/orientation/drift.cpp).
template <typename T>
DriftReport measureDrift(const DriftSetup& setup);

}  // namespace rasterpipe
