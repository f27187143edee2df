// The shading normal of every lane of a batch: the interpolated vertex normal (or the face
// normal when the mesh has none), perturbed by the material's normal texture (glTF 2.0
// §3.9.3), flipped on the back faces of double-sided materials (§3.9.5).
//
// The tangent frame of the normal texture:
// - with TANGENT (§3.7.2.1): T the interpolated tangent made orthogonal to N (Gram-Schmidt),
//   B = w · cross(N, T);
// - without: a per-pixel frame from the screen-space derivatives of the eye-space position
//   and of the normal texture's (transformed) texture coordinates over the lane's 2×2 quad
//   (coarse differences, as dFdx/dFdy give them): T = ∂P/∂u, the handedness from the sign of
//   −∂P/∂v against cross(N, T) (v runs down the image, the texture's +Y up), solved from
//   the 2×2 Jacobian of (u, v) over (x, y). This is the glTF Sample Viewer's method with
//   the handedness kept (the viewer takes B = cross(N, T), wrong for mirrored UVs).
//   It differs from MikkTSpace, which the spec names for tangents an exporter did not write:
//   MikkTSpace averages per-vertex tangents over the faces around a vertex and interpolates
//   them, so it is smooth across triangles; the per-pixel frame is constant over each
//   triangle (up to perspective) and changes at its edges. On a flat surface with affine UVs
//   both give the same frame; on curved low-polygon meshes a normal map baked against
//   MikkTSpace shows faint facets (docs/shading.md).
// On back faces N, T and B are all negated (as the Sample Viewer does): the same
// microgeometry seen from behind.
//
// Implements: the above. Does not implement: derivative-based tangents per pixel (not per
// quad), normal-map filtering (Toksvig and the like).
#pragma once

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/raster/fragment_batch.hpp>
#include <rasterpipe/scene/material.hpp>

namespace rasterpipe {

// The varying slots shadingNormals reads for `material`.
VaryingMask surfaceNormalVaryingsRead(const Material& material);

// The unit shading normal (eye space) of every lane of `batch`, live or not.
void shadingNormals(const Material& material, const FragmentBatch& batch, Vec3f normals[kMaxBatchLanes]);

// The tangent-space normal a normal texture's texel gives (§3.9.3):
// normalize((2 · rgb − 1) · (scale, scale, 1)).
Vec3f tangentSpaceNormal(Vec3f texel, float scale);

}  // namespace rasterpipe
