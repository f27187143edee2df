// What the debug views share (debug_views.hpp): display values as linear colour, the head light.
#include <cmath>

#include <rasterpipe/image/srgb.hpp>

#include "debug_views.hpp"

namespace rasterpipe {

Vec3f linearForDisplay(Vec3f display) {
    return {static_cast<float>(decodeSrgb(display.x)), static_cast<float>(decodeSrgb(display.y)),
            static_cast<float>(decodeSrgb(display.z))};
}

float headLight(Vec3f faceNormal, Vec3f eyePosition) {
    const Vec3f v = lengthSquared(eyePosition) > 0 ? normalize(-eyePosition) : Vec3f{0, 0, 1};
    return 0.5f + 0.5f * std::abs(dot(faceNormal, v));
}

}  // namespace rasterpipe
