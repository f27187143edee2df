// The human-readable description of a gimbal-lock report (gimbal_lock.hpp).
#include <rasterpipe/orientation/gimbal_lock.hpp>

#include <cstdio>
#include <string>

namespace rasterpipe {

namespace {

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value + 0.0);
    return buffer;
}

std::string formatVector(Vec3d v) {
    // Axes at lock are coordinate axes up to rounding; print 1e-17 as 0.
    auto clean = [](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; };
    std::string text = "(";  // built by += : GCC 12's -Wrestrict misfires on "literal" + string
    text += formatNumber(clean(v.x));
    text += ", ";
    text += formatNumber(clean(v.y));
    text += ", ";
    text += formatNumber(clean(v.z));
    text += ")";
    return text;
}

}  // namespace

std::string describeGimbalLock(const GimbalLockReport<double>& report, const std::string& name,
                               Vec3d anglesDegrees) {
    std::string triple = name + " " + formatVector(anglesDegrees);
    if (!report.nearLock) return triple + " is " + formatNumber(report.degreesFromLock) + "° from gimbal lock";
    std::string where = report.atLock ? " is at gimbal lock"
                                      : " is " + formatNumber(report.degreesFromLock) + "° from gimbal lock";
    Vec3d lost = normalize(cross(report.angleAxes[0], report.angleAxes[1]));
    std::string text = triple + where + ": the 1st and 3rd angles both turn about the world axis " +
                       formatVector(report.angleAxes[2]) + ", so only their " +
                       (report.sumMatters ? "sum" : "difference") + " matters";
    if (report.atLock) {
        text += "; no small change of any angle turns the orientation about " + formatVector(lost);
    } else {
        text += " and turning about " + formatVector(lost) + " needs large angle changes";
    }
    return text;
}

}  // namespace rasterpipe
