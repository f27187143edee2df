// The twelve axis orders of fixed and Euler angles (Parent, ch. 2, "Fixed angles",
// "Euler angles": "Fixed order: e.g., x, y, z; also could be x, y, x").
//
// An order names the axes in the order the angles are written: "xyz" is (α about x, β about
// y, γ about z). Six orders use three distinct axes (xyz, xzy, yxz, yzx, zxy, zyx), six repeat
// the first axis last (xyx, xzx, yxy, yzy, zxz, zyz).
// Implements: the order type, its name, parsing a name, the list of all twelve.
// Does not implement: what the angles mean (fixed_angles.hpp, euler_angles.hpp).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace rasterpipe {

struct AxisOrder {
    int first = 0, second = 1, third = 2;  // 0 = x, 1 = y, 2 = z

    // True for the six orders that repeat the first axis last (xyx …): their middle angle
    // is canonical in [0°, 180°] instead of [−90°, 90°].
    constexpr bool repeatsAxis() const { return first == third; }
    // Fixed angles equal Euler angles in the reverse order (Parent, ch. 2, "Euler Angles").
    constexpr AxisOrder reversed() const { return {third, second, first}; }
    constexpr bool isValid() const {
        return first >= 0 && first < 3 && second >= 0 && second < 3 && third >= 0 && third < 3 &&
               first != second && second != third;
    }
    friend constexpr bool operator==(AxisOrder a, AxisOrder b) = default;
};

inline constexpr std::array<AxisOrder, 12> kAllAxisOrders{{
    {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
    {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2},
}};

inline std::string axisOrderName(AxisOrder order) {
    constexpr char kAxisNames[] = "xyz";
    return {kAxisNames[order.first], kAxisNames[order.second], kAxisNames[order.third]};
}

// "xyz" → {0, 1, 2}; anything that is not one of the twelve orders → nullopt.
inline std::optional<AxisOrder> parseAxisOrder(std::string_view name) {
    if (name.size() != 3) return std::nullopt;
    AxisOrder order;
    int* axes[3] = {&order.first, &order.second, &order.third};
    for (int i = 0; i < 3; ++i) {
        char c = name[static_cast<std::size_t>(i)];
        if (c < 'x' || c > 'z') return std::nullopt;
        *axes[i] = c - 'x';
    }
    if (!order.isValid()) return std::nullopt;
    return order;
}

}  // namespace rasterpipe
