// SPEC strings, representation names and canonical values (spec.hpp).
#include <rasterpipe/orientation/spec.hpp>

#include <rasterpipe/orientation/representation_lerp.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/orientation/axis_angle.hpp>
#include <rasterpipe/orientation/conversions.hpp>
#include <rasterpipe/orientation/euler_angles.hpp>
#include <rasterpipe/orientation/exponential_map.hpp>
#include <rasterpipe/orientation/fixed_angles.hpp>
#include <rasterpipe/orientation/interpolation.hpp>
#include <rasterpipe/orientation/orthonormalize.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>

namespace rasterpipe {

namespace {

[[noreturn]] void fail(const std::string& problem) { throw InputError("", "", problem); }

// Concatenation by += : GCC 12 at -O3 reports a false -Wrestrict for "literal" + std::string.
template <typename... Parts>
std::string concat(const Parts&... parts) {
    std::string text;
    (text += ... += parts);
    return text;
}

std::string orderList() {
    std::string list;
    for (AxisOrder order : kAllAxisOrders) {
        if (!list.empty()) list += ", ";
        list += axisOrderName(order);
    }
    return list;
}

std::string_view trim(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    return text;
}

std::string formatShort(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
}

std::vector<double> parseNumbers(std::string_view text) {
    std::vector<double> values;
    std::size_t start = 0;
    while (true) {
        std::size_t comma = text.find(',', start);
        std::string_view word = trim(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
        if (word.empty()) fail(concat("expected a comma-separated list of numbers, got '", text, "'"));
        std::string_view digits = word.front() == '+' ? word.substr(1) : word;
        if (digits.size() != word.size() && !digits.empty() && (digits.front() == '-' || digits.front() == '+'))
            fail(concat("'", word, "' is not a number"));
        double value = 0;
        auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (error == std::errc::result_out_of_range) fail(concat("'", word, "' is out of range"));
        if (error != std::errc() || end != digits.data() + digits.size() || digits.empty())
            fail(concat("'", word, "' is not a number"));
        values.push_back(value);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return values;
}

void requireCount(const Representation& representation, const std::vector<double>& values, std::size_t count) {
    if (values.size() != count)
        fail(concat(representationName(representation), " expects ", std::to_string(count), " numbers, got ",
                    std::to_string(values.size())));
    for (double value : values)
        if (!std::isfinite(value)) fail(concat(representationName(representation), ": NaN or infinite value"));
}

std::vector<double> canonicalDegrees(Vec3d anglesRadians) {
    // Radians → degrees can round π to 180.00000000000003; keep the documented ranges.
    auto wrap = [](double d) {
        if (d > 180.0) d = 180.0;
        if (d <= -180.0) d = 180.0;
        return d + 0.0;
    };
    return {wrap(degrees(anglesRadians.x)), degrees(anglesRadians.y) + 0.0, wrap(degrees(anglesRadians.z))};
}

// The middle angle's range after conversion to degrees: [−90, 90] or [0, 180].
std::vector<double> clampMiddle(std::vector<double> values, AxisOrder order) {
    double low = order.repeatsAxis() ? 0.0 : -90.0, high = order.repeatsAxis() ? 180.0 : 90.0;
    values[1] = std::min(std::max(values[1], low), high) + 0.0;
    return values;
}

}  // namespace

std::string representationName(const Representation& representation) {
    switch (representation.kind) {
        case Representation::Kind::Matrix: return "matrix";
        case Representation::Kind::Quaternion: return "quat";
        case Representation::Kind::AxisAngle: return "axis-angle";
        case Representation::Kind::ExpMap: return "expmap";
        case Representation::Kind::Fixed: return concat("fixed-", axisOrderName(representation.order));
        case Representation::Kind::Euler: return concat("euler-", axisOrderName(representation.order));
    }
    return "unknown";
}

Representation parseRepresentation(std::string_view name) {
    using Kind = Representation::Kind;
    if (name == "matrix") return {Kind::Matrix, {}};
    if (name == "quat") return {Kind::Quaternion, {}};
    if (name == "axis-angle") return {Kind::AxisAngle, {}};
    if (name == "expmap") return {Kind::ExpMap, {}};
    for (auto [prefix, kind] : {std::pair{std::string_view("fixed-"), Kind::Fixed}, {"euler-", Kind::Euler}}) {
        if (name.substr(0, prefix.size()) == prefix) {
            std::string_view orderText = name.substr(prefix.size());
            std::optional<AxisOrder> order = parseAxisOrder(orderText);
            if (!order)
                fail(concat("unknown axis order '", orderText, "' (expected one of ", orderList(), ")"));
            return {kind, *order};
        }
    }
    fail(concat("unknown representation '", name,
                "' (expected matrix, quat, axis-angle, expmap, fixed-ORDER or euler-ORDER)"));
}

std::vector<Representation> allRepresentations() {
    using Kind = Representation::Kind;
    std::vector<Representation> all = {{Kind::Matrix, {}}, {Kind::Quaternion, {}}, {Kind::AxisAngle, {}},
                                       {Kind::ExpMap, {}}};
    for (AxisOrder order : kAllAxisOrders) all.push_back({Kind::Fixed, order});
    for (AxisOrder order : kAllAxisOrders) all.push_back({Kind::Euler, order});
    return all;
}

Orientation orientationFromValues(const Representation& representation, const std::vector<double>& values) {
    using Kind = Representation::Kind;
    Orientation result;
    switch (representation.kind) {
        case Kind::Matrix: {
            requireCount(representation, values, 9);
            Mat3d m;
            for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = values[static_cast<std::size_t>(i)];
            double determinant = m.determinant();
            if (!(determinant > 0.0))
                fail(concat("matrix is not a rotation: determinant ", formatShort(determinant),
                            determinant < 0.0 ? " (a reflection)" : ""));
            double error = orthonormalityError(m);
            if (!(error <= kMatrixOrthonormalityTolerance))
                fail(concat("matrix is not a rotation: max |RᵀR − I| = ", formatShort(error), " exceeds 1e-6"));
            result.matrix = orthonormalizePolar(m);
            result.quaternion = matrixToQuaternion(result.matrix);
            break;
        }
        case Kind::Quaternion: {
            requireCount(representation, values, 4);
            Quaterniond q{values[0], values[1], values[2], values[3]};
            if (!(length(q) > 0.0)) fail("quat: the zero quaternion is not a rotation");
            result.quaternion = unit(q);
            result.matrix = quaternionToMatrix(result.quaternion);
            break;
        }
        case Kind::AxisAngle: {
            requireCount(representation, values, 4);
            Vec3d axis{values[1], values[2], values[3]};
            double axisLength = vectorLength(axis);
            if (!(axisLength > 0.0)) fail("axis-angle: the axis is zero");
            if (!std::isfinite(axisLength)) fail("axis-angle: the axis is too long");
            axis = axis / axisLength;
            CosSin<double> half = cosSinDegrees(values[0] / 2.0);
            result.quaternion = unit(Quaterniond{half.cos, axis * half.sin});
            result.matrix = axisAngleToMatrix(axis, cosSinDegrees(values[0]));
            break;
        }
        case Kind::ExpMap: {
            requireCount(representation, values, 3);
            Vec3d r{values[0], values[1], values[2]};
            if (!std::isfinite(vectorLength(r))) fail("expmap: the vector is too long");
            result.quaternion = expmapToQuaternion(r);
            result.matrix = quaternionToMatrix(result.quaternion);
            break;
        }
        case Kind::Fixed:
        case Kind::Euler: {
            requireCount(representation, values, 3);
            Vec3d anglesDegrees{values[0], values[1], values[2]};
            bool fixed = representation.kind == Kind::Fixed;
            result.matrix = fixed ? fixedAnglesDegreesToMatrix(representation.order, anglesDegrees)
                                  : eulerAnglesDegreesToMatrix(representation.order, anglesDegrees);
            result.quaternion = unit(fixed ? fixedAnglesDegreesToQuaternion(representation.order, anglesDegrees)
                                           : eulerAnglesDegreesToQuaternion(representation.order, anglesDegrees));
            break;
        }
    }
    return result;
}

SpecText splitSpec(std::string_view spec) {
    std::string_view text = trim(spec);
    std::size_t colon = text.find(':');
    if (colon == std::string_view::npos)
        fail(concat("expected REPR:NUMBERS such as 'fixed-xyz:10,20,30' or 'quat:1,0,0,0', got '", text, "'"));
    Representation representation = parseRepresentation(trim(text.substr(0, colon)));
    return {representation, parseNumbers(text.substr(colon + 1))};
}

Orientation parseOrientation(std::string_view spec) {
    SpecText parsed = splitSpec(spec);
    return orientationFromValues(parsed.representation, parsed.values);
}

Mat3d parseOrientationSpec(std::string_view spec) { return parseOrientation(spec).matrix; }

Mat3d orientationMatrixFromValues(std::string_view representationName, const std::vector<double>& values) {
    return orientationFromValues(parseRepresentation(representationName), values).matrix;
}

Orientation compose(const Orientation& a, const Orientation& b) {
    Orientation result;
    result.matrix = a.matrix * b.matrix;
    result.quaternion = unit(a.quaternion * b.quaternion);
    return result;
}

Orientation slerp(const Orientation& a, const Orientation& b, double t) {
    Orientation result;
    result.quaternion = slerp(a.quaternion, b.quaternion, t);
    result.matrix = quaternionToMatrix(result.quaternion);
    return result;
}

Orientation nlerp(const Orientation& a, const Orientation& b, double t) {
    Orientation result;
    result.quaternion = nlerp(a.quaternion, b.quaternion, t);
    result.matrix = quaternionToMatrix(result.quaternion);
    return result;
}

Orientation lerpInRepresentation(const Orientation& a, const Orientation& b, double t, const Representation& representation) {
    switch (representation.kind) {
        case Representation::Kind::Matrix:
            throw InputError("", "", "a lerp of matrices is not a rotation: interpolate in another representation");
        case Representation::Kind::Quaternion: return nlerp(a, b, t);
        default: break;
    }
    std::vector<double> from = representationValues(a, representation), to = representationValues(b, representation);
    std::vector<double> values(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) values[i] = from[i] + (to[i] - from[i]) * t;
    return orientationFromValues(representation, values);
}

std::vector<double> representationValues(const Orientation& orientation, const Representation& representation) {
    using Kind = Representation::Kind;
    switch (representation.kind) {
        case Kind::Matrix: {
            std::vector<double> values;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) values.push_back(orientation.matrix(r, c) + 0.0);
            return values;
        }
        case Kind::Quaternion: {
            Quaterniond q = canonicalQuaternion(orientation.quaternion);
            return {q.s, q.v.x, q.v.y, q.v.z};
        }
        case Kind::AxisAngle: {
            AxisAngled aa = quaternionToAxisAngle(orientation.quaternion);
            double angleDegrees = std::min(degrees(aa.angle), 180.0);
            return {angleDegrees + 0.0, aa.axis.x + 0.0, aa.axis.y + 0.0, aa.axis.z + 0.0};
        }
        case Kind::ExpMap: {
            Vec3d r = quaternionToExpmap(orientation.quaternion);
            return {r.x + 0.0, r.y + 0.0, r.z + 0.0};
        }
        case Kind::Fixed:
            return clampMiddle(canonicalDegrees(matrixToFixedAngles(orientation.matrix, representation.order).angles),
                               representation.order);
        case Kind::Euler:
            return clampMiddle(canonicalDegrees(matrixToEulerAngles(orientation.matrix, representation.order).angles),
                               representation.order);
    }
    return {};
}

}  // namespace rasterpipe
