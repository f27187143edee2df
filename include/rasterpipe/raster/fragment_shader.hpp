// The contract between the rasterizer and the CPU shader programs in shaders-cpu/.
//
// A fragment shader runs on a batch of fragments (fragment_batch.hpp): up to four 2×2 quads
// of one triangle, sixteen lanes, their varyings stored slot by slot so that a loop over the
// lanes is one SIMD loop. Shading runs once per pixel and triangle, like MSAA on a GPU
// (coverage and depth are per sample); each lane gets the perspective-correct varyings at its
// pixel centre and returns a linear-light, straight-alpha colour, or is discarded. Every back
// end calls shaders only through this interface, so a shader is written once for all of them.
//
// Implements: the batch call, the shader's statement of which varyings it reads (a back end
// may skip interpolating the others), and FragmentInput, one lane seen on its own (what the
// tracer prints, and what per-lane helper functions such as materialBaseColor take).
// A shader is a pure function of its batch: shading the same lane twice, or in another batch,
// gives the same colour (back ends rely on it to regroup fragments).
// Does not implement: shader-computed depth, sample-rate shading, multiple render targets.
#pragma once

#include <cstdint>

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/pipeline/varyings.hpp>
#include <rasterpipe/raster/fragment_batch.hpp>
#include <rasterpipe/scene/texture.hpp>

namespace rasterpipe {

class FragmentShader {
public:
    virtual ~FragmentShader() = default;

    // The varying slots this shader reads, a bit per VaryingSlot (varyings.hpp). A back end
    // may leave the other slots of a batch unset; it must interpolate these exactly.
    virtual VaryingMask varyingsRead() const { return kAllVaryings; }

    // False when this shader never discards a fragment (for any input). A back end may then
    // shade only the fragments that end up visible (hidden-surface removal, tiled_backend.cpp),
    // which gives the same picture only for a shader without discard; so the default is true.
    virtual bool mayDiscard() const { return true; }

    // Shades every lane of `batch` whose bit is set in batch.liveMask into `out` (colour per
    // lane, and out.discardMask). Lanes outside liveMask (helper lanes of a partly covered
    // quad) hold extrapolated varyings; a shader may compute them, e.g. for derivatives, and
    // their results are ignored.
    virtual void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const = 0;
};

}  // namespace rasterpipe
