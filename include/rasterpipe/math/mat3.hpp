// 3×3 matrix, templated on the scalar. Stored row-major (m[row][column]) so that it prints
// the way the notes write it; it multiplies column vectors, P' = M · P.
//
// Used for rotation matrices (RM) and for the normal matrix (inverse transpose of the
// upper-left 3×3 of a TM). Implements product, transpose, determinant, general inverse.
// Does not implement: decompositions (see orientation/ for orthonormalization).
#pragma once

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

template <typename T>
struct Mat3 {
    T m[3][3]{};

    static constexpr Mat3 identity() {
        Mat3 r;
        r.m[0][0] = r.m[1][1] = r.m[2][2] = T(1);
        return r;
    }
    static constexpr Mat3 fromRows(Vec3<T> r0, Vec3<T> r1, Vec3<T> r2) {
        Mat3 r;
        for (int c = 0; c < 3; ++c) {
            r.m[0][c] = r0[c];
            r.m[1][c] = r1[c];
            r.m[2][c] = r2[c];
        }
        return r;
    }
    static constexpr Mat3 fromColumns(Vec3<T> c0, Vec3<T> c1, Vec3<T> c2) {
        return fromRows(c0, c1, c2).transposed();
    }
    template <typename U>
    constexpr explicit Mat3(const Mat3<U>& other) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) m[r][c] = static_cast<T>(other.m[r][c]);
    }
    constexpr Mat3() = default;

    constexpr T& operator()(int r, int c) { return m[r][c]; }
    constexpr T operator()(int r, int c) const { return m[r][c]; }
    constexpr Vec3<T> row(int r) const { return {m[r][0], m[r][1], m[r][2]}; }
    constexpr Vec3<T> column(int c) const { return {m[0][c], m[1][c], m[2][c]}; }
    constexpr void setColumn(int c, Vec3<T> v) {
        m[0][c] = v.x;
        m[1][c] = v.y;
        m[2][c] = v.z;
    }

    constexpr Mat3 transposed() const {
        Mat3 r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) r.m[i][j] = m[j][i];
        return r;
    }

    constexpr T determinant() const {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    }

    // Inverse by the adjugate; a singular matrix returns all zeros (callers that can meet
    // one check determinant() first).
    constexpr Mat3 inverse() const {
        T det = determinant();
        Mat3 r;
        if (det == T(0)) return r;
        T inv = T(1) / det;
        r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * inv;
        r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * inv;
        r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * inv;
        r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * inv;
        r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * inv;
        r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * inv;
        r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * inv;
        r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * inv;
        r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * inv;
        return r;
    }

    friend constexpr Mat3 operator*(const Mat3& a, const Mat3& b) {
        Mat3 r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
        return r;
    }
    friend constexpr Vec3<T> operator*(const Mat3& a, Vec3<T> v) {
        return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
                a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
                a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
    }
    friend constexpr Mat3 operator*(const Mat3& a, T s) {
        Mat3 r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] * s;
        return r;
    }
    friend constexpr Mat3 operator+(const Mat3& a, const Mat3& b) {
        Mat3 r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] + b.m[i][j];
        return r;
    }
    friend constexpr Mat3 operator-(const Mat3& a, const Mat3& b) { return a + b * T(-1); }
    friend constexpr bool operator==(const Mat3& a, const Mat3& b) {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (a.m[i][j] != b.m[i][j]) return false;
        return true;
    }
};

using Mat3f = Mat3<float>;
using Mat3d = Mat3<double>;

}  // namespace rasterpipe
