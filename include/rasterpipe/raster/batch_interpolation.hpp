// The perspective-correct varyings of every lane of a fragment batch, vectorized across the
// lanes with Google Highway and dispatched at run time to the widest instruction set the
// machine has (SSE4, AVX2 or AVX-512).
//
// Exactness: each lane gets the same float as interpolateVaryings (triangle_setup.hpp) at its
// pixel centre: the attribute barycentrics λ from the setup's planes, qᵢ = λᵢ/wᵢ normalised to
// sum to 1 (Heckbert & Moreton 1991), a = Σ qᵢ aᵢ, in the same IEEE double operations in the
// same order, rounded to float once.
//
// Implements: the slots in batch.varyingMask, for the batch's quads, when the setup's
// attribute planes are valid.
// Does not implement: the fallback for triangles degenerate before snapping, or texture
// derivatives (fragment_quad.cpp does both).
#pragma once

#include <rasterpipe/raster/fragment_batch.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

namespace rasterpipe {

// Requires setup.attributePlanesValid.
void interpolateBatchVaryings(FragmentBatch& batch, const TriangleSetup& setup);

}  // namespace rasterpipe
