#include <rasterpipe/scene/camera.hpp>

#include <cmath>

#include <rasterpipe/math/transforms.hpp>

namespace rasterpipe {

Mat4d Camera::projection(double viewportAspect) const {
    if (kind == ProjectionKind::Orthographic) return orthographic(-xmag, xmag, -ymag, ymag, znear, zfar);
    double aspect = aspectRatio.value_or(viewportAspect);
    if (std::isinf(zfar)) return perspectiveInfinite(yfov, aspect, znear);
    return perspective(yfov, aspect, znear, zfar);
}

}  // namespace rasterpipe
