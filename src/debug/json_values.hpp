// JSON values for the debugger's machine output, with numbers rounded to a fixed precision
// (9 significant digits, the precision of a float) so that the text is stable: the golden
// traces under tests/debug/ compare it exactly. Internal to rasterpipe_debug.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/pipeline/varyings.hpp>
#include <rasterpipe/raster/fixed_point.hpp>

namespace rasterpipe::debug {

inline constexpr int kJsonSignificantDigits = 9;

// The double nearest to `value` printed with %.9g; −0 becomes 0, non-finite values null.
inline nlohmann::ordered_json jsonNumber(double value) {
    if (!std::isfinite(value)) return nullptr;
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", kJsonSignificantDigits, value + 0.0);
    double rounded = std::strtod(buffer, nullptr);
    return rounded + 0.0;
}

template <typename T>
nlohmann::ordered_json jsonVec(Vec2<T> v) { return {jsonNumber(v.x), jsonNumber(v.y)}; }
template <typename T>
nlohmann::ordered_json jsonVec(Vec3<T> v) { return {jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)}; }
template <typename T>
nlohmann::ordered_json jsonVec(Vec4<T> v) { return {jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z), jsonNumber(v.w)}; }

// A matrix as rows, the way it is stored and printed (m[row][column]).
inline nlohmann::ordered_json jsonMatrix(const Mat4d& m) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r) rows.push_back(jsonVec(m.row(r)));
    return rows;
}

inline nlohmann::ordered_json jsonFixedPoint(FixedPoint2 p) { return {p.x, p.y}; }

// The varyings by slot name (the unnamed spare slots are left out).
inline nlohmann::ordered_json jsonVaryings(const Varyings& v) {
    return {{"color", jsonVec(v.color())},
            {"texcoord", jsonVec(v.texcoord())},
            {"texcoord1", jsonVec(v.texcoord1())},
            {"normal", jsonVec(v.normal())},
            {"eye_position", jsonVec(v.eyePosition())}};
}

// Outcode bits as the names of the planes a point is outside of.
nlohmann::ordered_json jsonPlaneNames(std::uint8_t bits);

}  // namespace rasterpipe::debug
