// Helpers for rasterizer tests: screen-space triangles made by hand, and a shader that
// counts how often each pixel is shaded (with the depth test off and one sample per pixel,
// that is the number of triangles covering the pixel centre).
#pragma once

#include <map>
#include <utility>
#include <vector>

#include <rasterpipe/raster/raster_backend.hpp>

namespace rasterpipe::test {

inline ScreenVertex screenVertex(double x, double y, double depth = 0.5, double inverseW = 1.0) {
    ScreenVertex v;
    v.position = {x, y};
    v.depth = depth;
    v.inverseW = inverseW;
    return v;
}

inline ScreenTriangle screenTriangle(Vec2d a, Vec2d b, Vec2d c) {
    ScreenTriangle t;
    t.vertices = {screenVertex(a.x, a.y), screenVertex(b.x, b.y), screenVertex(c.x, c.y)};
    return t;
}

class CountingShader final : public FragmentShader {
public:
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override {
        for (int lane = 0; lane < batch.laneCount(); ++lane) {
            out.setColor(lane, {1, 1, 1, 1});
            if (batch.isLive(lane)) ++hits[{batch.laneX(lane), batch.laneY(lane)}];
        }
    }
    mutable std::map<std::pair<int, int>, int> hits;
};

// Rasterizes `triangles` into a width × height target with one sample per pixel and no
// depth test; returns the per-pixel hit counts.
inline std::map<std::pair<int, int>, int> countHits(const std::vector<ScreenTriangle>& triangles, int width,
                                                    int height) {
    Framebuffer target(width, height, 1);
    CountingShader shader;
    DrawState state;
    state.shader = &shader;
    state.depthTest = false;
    state.depthWrite = false;
    makeReferenceBackend()->drawTriangles(triangles, state, target);
    return shader.hits;
}

}  // namespace rasterpipe::test
