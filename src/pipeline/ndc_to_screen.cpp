#include <rasterpipe/pipeline/ndc_to_screen.hpp>

#include <rasterpipe/math/transforms.hpp>

namespace rasterpipe {

Mat4d screenTransform(const Viewport& viewport) {
    // viewport() is exact in binary floating point for these coefficients (w/2, h/2, 1/2),
    // so this is the TM of the notes applied literally.
    return rasterpipe::viewport(static_cast<double>(viewport.width), static_cast<double>(viewport.height));
}

ScreenVertex mapNdcVertexToScreen(const NdcVertex& vertex, const Viewport& viewport) {
    return mapNdcVertexToScreen(vertex, screenTransform(viewport));
}

ScreenPolygon mapNdcToScreen(const NdcPolygon& polygon, const Viewport& viewport) {
    ScreenPolygon out;
    out.count = polygon.count;
    for (int i = 0; i < polygon.count; ++i) out.vertices[i] = mapNdcVertexToScreen(polygon.vertices[i], viewport);
    return out;
}

}  // namespace rasterpipe
