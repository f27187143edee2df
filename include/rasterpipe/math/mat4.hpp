// 4×4 homogeneous transformation matrix (TM), templated on the scalar.
//
// Stored row-major (m[row][column]) exactly as the notes print it:
//     [ a b c tx ]
//     [ e f g ty ]     P' = M · P, with P = (x, y, z, 1) a column vector.
//     [ i j k tz ]
//     [ 0 0 0 1  ]
// Concatenation follows from that: M = A · B applies B first, then A (Parent, ch. 2,
// "Concatenating TMs").
//
// Implements: product, point/direction/homogeneous transform, transpose, general inverse
// (cofactor expansion) and the rigid fast path (R^T, −R^T t).
// Does not implement: decomposition into TRS (the glTF loader composes, it never decomposes).
#pragma once

#include <cmath>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

template <typename T>
struct Mat4 {
    T m[4][4]{};

    constexpr Mat4() = default;
    template <typename U>
    constexpr explicit Mat4(const Mat4<U>& other) {
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) m[r][c] = static_cast<T>(other.m[r][c]);
    }

    static constexpr Mat4 identity() {
        Mat4 r;
        r.m[0][0] = r.m[1][1] = r.m[2][2] = r.m[3][3] = T(1);
        return r;
    }
    // Embeds a 3×3 (rotation, scale, shear) as the upper-left of a TM with no translation.
    static constexpr Mat4 fromMat3(const Mat3<T>& a) {
        Mat4 r = identity();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j];
        return r;
    }
    // glTF and OpenGL store matrices column-major; this reads 16 such numbers.
    static constexpr Mat4 fromColumnMajor(const T* values) {
        Mat4 r;
        for (int c = 0; c < 4; ++c)
            for (int row = 0; row < 4; ++row) r.m[row][c] = values[c * 4 + row];
        return r;
    }

    constexpr T& operator()(int r, int c) { return m[r][c]; }
    constexpr T operator()(int r, int c) const { return m[r][c]; }
    constexpr Vec4<T> row(int r) const { return {m[r][0], m[r][1], m[r][2], m[r][3]}; }
    constexpr Vec4<T> column(int c) const { return {m[0][c], m[1][c], m[2][c], m[3][c]}; }

    constexpr Mat3<T> upperLeft3x3() const {
        Mat3<T> r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) r.m[i][j] = m[i][j];
        return r;
    }
    constexpr Vec3<T> translation() const { return {m[0][3], m[1][3], m[2][3]}; }

    constexpr Mat4 transposed() const {
        Mat4 r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
        return r;
    }

    // True when the bottom row is (0 0 0 1): the TM is affine and points keep w = 1.
    constexpr bool isAffine() const {
        return m[3][0] == T(0) && m[3][1] == T(0) && m[3][2] == T(0) && m[3][3] == T(1);
    }

    // True when no element is NaN or infinite: a TM composed from finite ones can overflow.
    bool isFinite() const {
        for (const auto& row : m)
            for (T v : row)
                if (!std::isfinite(v)) return false;
        return true;
    }

    constexpr T determinant() const { return cofactorPairs().determinant(); }

    // General inverse by 2×2 sub-determinants (Laplace expansion along row pairs).
    // A singular matrix returns all zeros; callers that can meet one check determinant().
    constexpr Mat4 inverse() const {
        const auto& a = m;
        const CofactorPairs p = cofactorPairs();
        const T s0 = p.s[0], s1 = p.s[1], s2 = p.s[2], s3 = p.s[3], s4 = p.s[4], s5 = p.s[5];
        const T c0 = p.c[0], c1 = p.c[1], c2 = p.c[2], c3 = p.c[3], c4 = p.c[4], c5 = p.c[5];
        T det = p.determinant();
        Mat4 r;
        if (det == T(0)) return r;
        T inv = T(1) / det;
        r.m[0][0] = (a[1][1] * c5 - a[1][2] * c4 + a[1][3] * c3) * inv;
        r.m[0][1] = (-a[0][1] * c5 + a[0][2] * c4 - a[0][3] * c3) * inv;
        r.m[0][2] = (a[3][1] * s5 - a[3][2] * s4 + a[3][3] * s3) * inv;
        r.m[0][3] = (-a[2][1] * s5 + a[2][2] * s4 - a[2][3] * s3) * inv;
        r.m[1][0] = (-a[1][0] * c5 + a[1][2] * c2 - a[1][3] * c1) * inv;
        r.m[1][1] = (a[0][0] * c5 - a[0][2] * c2 + a[0][3] * c1) * inv;
        r.m[1][2] = (-a[3][0] * s5 + a[3][2] * s2 - a[3][3] * s1) * inv;
        r.m[1][3] = (a[2][0] * s5 - a[2][2] * s2 + a[2][3] * s1) * inv;
        r.m[2][0] = (a[1][0] * c4 - a[1][1] * c2 + a[1][3] * c0) * inv;
        r.m[2][1] = (-a[0][0] * c4 + a[0][1] * c2 - a[0][3] * c0) * inv;
        r.m[2][2] = (a[3][0] * s4 - a[3][1] * s2 + a[3][3] * s0) * inv;
        r.m[2][3] = (-a[2][0] * s4 + a[2][1] * s2 - a[2][3] * s0) * inv;
        r.m[3][0] = (-a[1][0] * c3 + a[1][1] * c1 - a[1][2] * c0) * inv;
        r.m[3][1] = (a[0][0] * c3 - a[0][1] * c1 + a[0][2] * c0) * inv;
        r.m[3][2] = (-a[3][0] * s3 + a[3][1] * s1 - a[3][2] * s0) * inv;
        r.m[3][3] = (a[2][0] * s3 - a[2][1] * s1 + a[2][2] * s0) * inv;
        return r;
    }

    // Fast inverse of a rigid TM [R t; 0 1] (R orthonormal): [R^T  −R^T t; 0 1].
    // Exact for rigid transforms only; the camera's world → eye matrix uses it.
    constexpr Mat4 rigidInverse() const {
        Mat3<T> rt = upperLeft3x3().transposed();
        Vec3<T> t = rt * translation();
        Mat4 r = fromMat3(rt);
        r.m[0][3] = -t.x;
        r.m[1][3] = -t.y;
        r.m[2][3] = -t.z;
        return r;
    }

private:
    // The 2×2 determinants of rows 0–1 (s) and rows 2–3 (c) that both determinant() and
    // inverse() are built from.
    struct CofactorPairs {
        T s[6], c[6];
        constexpr T determinant() const {
            return s[0] * c[5] - s[1] * c[4] + s[2] * c[3] + s[3] * c[2] - s[4] * c[1] + s[5] * c[0];
        }
    };
    constexpr CofactorPairs cofactorPairs() const {
        const auto& a = m;
        return {{a[0][0] * a[1][1] - a[1][0] * a[0][1], a[0][0] * a[1][2] - a[1][0] * a[0][2],
                 a[0][0] * a[1][3] - a[1][0] * a[0][3], a[0][1] * a[1][2] - a[1][1] * a[0][2],
                 a[0][1] * a[1][3] - a[1][1] * a[0][3], a[0][2] * a[1][3] - a[1][2] * a[0][3]},
                {a[2][0] * a[3][1] - a[3][0] * a[2][1], a[2][0] * a[3][2] - a[3][0] * a[2][2],
                 a[2][0] * a[3][3] - a[3][0] * a[2][3], a[2][1] * a[3][2] - a[3][1] * a[2][2],
                 a[2][1] * a[3][3] - a[3][1] * a[2][3], a[2][2] * a[3][3] - a[3][2] * a[2][3]}};
    }

public:
    friend constexpr Mat4 operator*(const Mat4& a, const Mat4& b) {
        Mat4 r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j] +
                            a.m[i][3] * b.m[3][j];
        return r;
    }
    friend constexpr Vec4<T> operator*(const Mat4& a, Vec4<T> v) {
        return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z + a.m[0][3] * v.w,
                a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z + a.m[1][3] * v.w,
                a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z + a.m[2][3] * v.w,
                a.m[3][0] * v.x + a.m[3][1] * v.y + a.m[3][2] * v.z + a.m[3][3] * v.w};
    }
    friend constexpr bool operator==(const Mat4& a, const Mat4& b) {
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                if (a.m[i][j] != b.m[i][j]) return false;
        return true;
    }
};

// Transforms a point (w = 1) by an affine TM and drops w.
template <typename T>
constexpr Vec3<T> transformPoint(const Mat4<T>& a, Vec3<T> p) {
    return (a * Vec4<T>(p, T(1))).xyz();
}

// Transforms a direction (w = 0): translation does not apply.
template <typename T>
constexpr Vec3<T> transformDirection(const Mat4<T>& a, Vec3<T> d) {
    return (a * Vec4<T>(d, T(0))).xyz();
}

// Normals transform by the inverse transpose of the upper-left 3×3 so that they stay
// perpendicular to surfaces under non-uniform scale and shear.
template <typename T>
constexpr Mat3<T> normalMatrix(const Mat4<T>& a) {
    return a.upperLeft3x3().inverse().transposed();
}

using Mat4f = Mat4<float>;
using Mat4d = Mat4<double>;

}  // namespace rasterpipe
