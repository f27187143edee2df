// Cosine and sine of an angle given in degrees, exact at every multiple of 90°, and with
// cos = |sin| = fl(√½) at odd multiples of 45°.
//
// Degrees are the user interface (style guide). cos(radians(90)) is 6.1e-17, not 0, because
// π/2 is not a double; reducing the angle in degrees first (exactly: fmod by 360 and
// subtraction of a multiple of 90 are exact in binary floating point) makes
// `fixed-xyz:0,90,0` a matrix of exact 0s and 1s, puts a 180° quaternion exactly in the
// s = 0 hemisphere, and makes gimbal lock exact when the user typed it exactly. At 45° the
// library cos and sin of fl(π/4) differ in the last bit; making them equal gives the 90°
// quaternion [√½, √½ A], whose angle 2 atan2(‖v‖, s) is then exactly 90.00 in degrees.
// Implements: cosSinDegrees. Does not implement: anything in radians (use std::cos/sin).
#pragma once

#include <cmath>

#include <rasterpipe/math/angles.hpp>

namespace rasterpipe {

template <typename T>
struct CosSin {
    T cos, sin;
};

template <typename T>
CosSin<T> cosSinDegrees(T angleDegrees) {
    T reduced = std::fmod(angleDegrees, T(360));  // exact, in (−360, 360)
    T quarterTurns = std::round(reduced / T(90));  // −4 … 4
    T rest = reduced - quarterTurns * T(90);        // exact (Sterbenz), in [−45, 45]
    T c = std::cos(radians(rest)), s = std::sin(radians(rest));
    if (rest == T(0)) s = T(0);  // keep the sign of zero positive
    if (std::abs(rest) == T(45)) {
        c = std::sqrt(T(0.5));
        s = rest > T(0) ? c : -c;
    }
    int quadrant = static_cast<int>(quarterTurns) & 3;  // two's complement: −1 → 3
    switch (quadrant) {
        case 0: return {c, s};
        case 1: return {-s + T(0), c};
        case 2: return {-c, -s + T(0)};
        default: return {s, -c};
    }
}

}  // namespace rasterpipe
