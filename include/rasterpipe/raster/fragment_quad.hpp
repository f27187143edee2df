// Filling fragment batches (fragment_batch.hpp) from a triangle's setup: the one definition
// of every value a fragment shader sees. Every back end, and the tracer, builds its shader
// inputs with these functions, so they agree bit for bit whatever order or grouping they
// shade in: a lane's varyings depend only on its pixel, and its texture derivatives only on
// its quad (or, by the PerPixel rule, on its pixel's neighbours), never on which other
// lanes happen to share the batch.
//
// Implements: quad positions on GL's grid; perspective-correct varyings at the four lane
// centres of a quad (extrapolated outside the triangle, as GPUs do for helper pixels);
// texture derivatives by each TextureLodRule (texture.hpp); one-fragment batches for lines
// and points; shading one pixel through a batch (the reference back end and the tracer).
// Does not implement: coverage or depth (triangle_setup.hpp, the back ends).
#pragma once

#include <cstdint>

#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

namespace rasterpipe {

// The quad that holds a pixel: its lane-0 pixel, and the pixel's lane in it.
struct QuadPosition {
    int x = 0, y = 0;  // image pixel of lane 0 (even column, even GL row)
    int lane = 0;      // 0 … 3
};

// The quad of pixel (x, y) in an image `framebufferHeight` rows high.
QuadPosition quadOfPixel(int x, int y, int framebufferHeight);

// Starts an empty batch for the fragments of `triangle`, interpolating the slots in `varyings`.
void beginFragmentBatch(FragmentBatch& batch, const ScreenTriangle& triangle, TextureLodRule rule,
                        VaryingMask varyings);

// Appends the quad whose lane 0 is pixel (quadX, quadY) (see quadOfPixel), with `liveLanes`
// (4 bits, lane 0 in bit 0) marked live. The batch must have room (quadCount < kMaxBatchQuads).
void appendFragmentQuad(FragmentBatch& batch, int quadX, int quadY, std::uint32_t liveLanes);

// Fills the batch's varying slots at the four pixel centres of every quad appended and, when
// texture coordinates are among them, their derivatives by the batch's rule: once, after the
// last append and before shading (all lanes at once: batch_interpolation.hpp).
void interpolateFragmentBatch(FragmentBatch& batch, const TriangleSetup& setup);

// A batch of one live fragment at pixel (x, y) with the given varyings and no texture
// derivatives (lines and points: they have no area to take derivatives over).
void setSingleFragment(FragmentBatch& batch, int x, int y, const Varyings& varyings, Vec3f faceNormal,
                       TextureLodRule rule);

// The shader input of pixel (x, y) of a triangle, every varying slot interpolated.
FragmentInput fragmentInputAt(const TriangleSetup& setup, const ScreenTriangle& triangle, int x, int y,
                              TextureLodRule rule, int framebufferHeight);

// Shades pixel (x, y) of a triangle alone (its quad, one lane live); writes the lane's input
// to `input` when given.
FragmentOutput shadeFragment(const FragmentShader& shader, const TriangleSetup& setup, const ScreenTriangle& triangle,
                             int x, int y, TextureLodRule rule, int framebufferHeight, FragmentInput* input = nullptr);

}  // namespace rasterpipe
