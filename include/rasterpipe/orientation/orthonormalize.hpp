// Orthonormalizing a rotation matrix that has drifted (Parent, ch. 2, "Orthonormalizing a
// RM", "Error considerations: orthonormalization — rotation matrix: orthogonal, unit-length
// columns; iterate update by taking cross product of 2 vectors; scale to unit length").
//
// Implements:
//  * orthonormalizeByCrossProducts — the notes' method: keep the x column's direction,
//    z = x × y, y = z × x, scale each to unit length; repeated `passes` times (a second pass
//    removes the rounding of the first). Biased: x keeps its direction, z absorbs the error.
//  * orthonormalizePolar — the symmetric variant: the orthonormal polar factor, the rotation
//    nearest to M in the Frobenius norm, by Newton's iteration X ← (X + X⁻ᵀ)/2 (Higham 1986).
//    No column is preferred.
// Both return a matrix with orthonormality error at rounding level (tested to 1e-12 in
// double). Neither repairs a reflection (det < 0) or a singular matrix.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>

namespace rasterpipe {

template <typename T>
Mat3<T> orthonormalizeByCrossProducts(const Mat3<T>& m, int passes = 2) {
    Mat3<T> r = m;
    for (int pass = 0; pass < passes; ++pass) {
        Vec3<T> x = normalize(r.column(0));
        Vec3<T> z = normalize(cross(x, r.column(1)));
        Vec3<T> y = normalize(cross(z, x));
        r = Mat3<T>::fromColumns(x, y, z);
    }
    return r;
}

template <typename T>
Mat3<T> orthonormalizePolar(const Mat3<T>& m) {
    // Quadratic convergence: from orthonormality error 1e-2, four steps reach rounding. The
    // cap only guards against a nearly singular input.
    constexpr int kMaxIterations = 32;
    Mat3<T> x = m;
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        Mat3<T> next = (x + x.inverse().transposed()) * T(0.5);
        T change = 0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) change = std::max(change, std::abs(next(r, c) - x(r, c)));
        x = next;
        if (change <= T(4) * std::numeric_limits<T>::epsilon()) break;
    }
    return x;
}

}  // namespace rasterpipe
