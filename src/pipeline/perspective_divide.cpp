#include <rasterpipe/pipeline/perspective_divide.hpp>

#include <cassert>

namespace rasterpipe {

NdcPolygon divideByW(const ClippedPolygon& polygon) {
    NdcPolygon out;
    out.count = polygon.count;
    for (int i = 0; i < polygon.count; ++i) {
        const ClipSpaceVertex& v = polygon.vertices[i].vertex;
        assert(v.position.w > 0 && "the near clip plane removes w <= 0");
        double inverseW = 1.0 / v.position.w;
        out.vertices[i].ndc = v.position.xyz() * inverseW;
        out.vertices[i].inverseW = inverseW;
        out.vertices[i].varyings = v.varyings;
    }
    return out;
}

}  // namespace rasterpipe
