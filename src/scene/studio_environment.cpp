// The built-in neutral studio environment (environment_light.hpp): grey, procedural, so that
// an asset without lights is lit as a product shot would be, and deterministic (no file).
//
// Radiance (linear, grey): a sky gradient from 0.45 at the horizon to 0.8 overhead, a floor
// of 0.12 below the horizon blending into it over 5°, a key softbox (radiance 6, ~24° across)
// at azimuth 35° to the left of glTF's default view direction and 35° up, seen from the
// object, i.e. behind the camera's left shoulder; a fill softbox (radiance 2) at 50° to the
// right, 20° up; a rim strip (radiance 3) behind the object, 15° up. Soft edges (smoothstep
// over 4°), so that prefiltering has no aliasing to hide.
#include <rasterpipe/scene/environment_light.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rasterpipe {

namespace {

constexpr double kPiD = std::numbers::pi;
constexpr int kStudioWidth = 256, kStudioHeight = 128;

double smoothstep(double e0, double e1, double x) {
    double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

Vec3d directionAt(double azimuthDegrees, double elevationDegrees) {
    // Azimuth 0 towards +Z (where glTF's default camera stands, looking down −Z), positive
    // towards the viewer's left (−X).
    double a = azimuthDegrees * kPiD / 180, e = elevationDegrees * kPiD / 180;
    return {-std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
}

// A round softbox of angular radius `radiusDegrees` about `centre`, soft over 4°.
double softbox(const Vec3d& d, const Vec3d& centre, double radiusDegrees) {
    double angle = std::acos(std::clamp(dot(d, centre), -1.0, 1.0)) * 180 / kPiD;
    return 1 - smoothstep(radiusDegrees - 2, radiusDegrees + 2, angle);
}

}  // namespace

EnvironmentImage makeStudioEnvironment() {
    EnvironmentImage image;
    image.width = kStudioWidth;
    image.height = kStudioHeight;
    image.texels.resize(static_cast<std::size_t>(kStudioWidth) * kStudioHeight);
    const Vec3d key = directionAt(35, 35), fill = directionAt(-50, 20), rim = directionAt(180, 15);
    for (int y = 0; y < kStudioHeight; ++y) {
        double theta = (y + 0.5) / kStudioHeight * kPiD;
        for (int x = 0; x < kStudioWidth; ++x) {
            double phi = (x + 0.5) / kStudioWidth * 2 * kPiD - kPiD;
            Vec3d d{std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
            double elevation = 90 - theta * 180 / kPiD;
            double sky = 0.45 + 0.35 * std::max(0.0, d.y);
            double ground = 0.12;
            double value = ground + (sky - ground) * smoothstep(-5, 0, elevation);
            value += 6 * softbox(d, key, 12) + 2 * softbox(d, fill, 10) + 3 * softbox(d, rim, 8);
            image.texels[static_cast<std::size_t>(y) * kStudioWidth + x] = Vec3f{1, 1, 1} * static_cast<float>(value);
        }
    }
    return image;
}

}  // namespace rasterpipe
