#include <rasterpipe/pipeline/perspective_divide.hpp>

#include <cassert>

namespace rasterpipe {

NdcPolygon divideByW(const ClippedPolygon& polygon) {
    NdcPolygon out;
    out.count = polygon.count;
    for (int i = 0; i < polygon.count; ++i) {
        const ClipSpaceVertex& v = polygon.vertices[i].vertex;
        assert(v.position.w > 0 && "the near clip plane removes w <= 0");
        out.vertices[i] = divideVertexByW(v);
    }
    return out;
}

}  // namespace rasterpipe
