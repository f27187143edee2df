// The program the gdb pretty-printer test (gdb_printers.gdb) debugs: built with -O0 -g and
// its own copy of the clipping stage, so that `break rasterpipe::clipToFrustum` stops with
// the stage's arguments and locals visible, as in the debug preset.
#include <cstdio>

#include <rasterpipe/debug/trace_records.hpp>
#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/quaternion.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>

using namespace rasterpipe;

int main() {
    Vec3d position{1.5, -2.0, 0.25};
    Mat4d modelToWorld = translate(Vec3d{1, 2, 3}) * scale(Vec3d{2, 2, 2});
    Quaterniond orientation{0.5, 0.5, -0.5, 0.5};
    // One vertex left of the left plane (x < −w): the clipper adds two vertices on that plane.
    ClipSpaceTriangle triangle;
    triangle.vertices[0].position = {-3, 0, 0, 1};
    triangle.vertices[1].position = {0.5, -0.5, 0, 1};
    triangle.vertices[2].position = {0.5, 0.5, 0, 1};
    ClippedPolygon polygon = clipToFrustum(triangle);

    debug::TriangleJourney journey;
    journey.instanceName = "gdb subject";
    journey.triangleIndex = 7;
    journey.clipped = polygon;
    debug::TracedFragment fragment;
    fragment.verdict = "written to 4 of 4 covered samples";
    fragment.coverage = 0xf;
    fragment.passedDepth = 0xf;
    std::printf("%d vertices, %g %g %g %g %d %u\n", polygon.count, position.x, modelToWorld.m[0][3], orientation.s,
                static_cast<double>(journey.triangleIndex), fragment.coverage, static_cast<unsigned>(polygon.planesCut));
    return polygon.count == 4 ? 0 : 1;  // a breakpoint target after everything is built
}
