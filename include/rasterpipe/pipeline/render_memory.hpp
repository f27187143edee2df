// The memory one render of a scene takes (docs/reliability.md, "Limits"), computed from the
// sizes of the structures it allocates so that it can be checked against --max-memory before
// any of them is: the framebuffer (colour and depth per sample, image/framebuffer.hpp), the
// resolved and encoded images that follow it, and the largest instance's passage through the
// front end (its world, eye and clip vertices, its screen triangles and the back end's
// setups and tile bins).
// Does not implement: measuring (docs/reliability.md compares the estimate with peak RSS),
// the debugger's recordings (`stages`, `trace`), or anything a loader has charged already.
#pragma once

#include <cstdint>
#include <string>

#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

class MemoryBudget;

// Bytes per framebuffer sample: linear RGBA float colour and float depth, as
// image/framebuffer.hpp stores them.
inline constexpr std::uint64_t kFramebufferBytesPerSample = 4 * sizeof(float) + sizeof(float);

struct RenderMemory {
    std::uint64_t framebuffer = 0;  // width × height × samples × kFramebufferBytesPerSample
    std::uint64_t output = 0;       // the resolved linear image and the encoded 8-bit one
    std::uint64_t geometry = 0;     // the largest instance through the front end and binning
    std::uint64_t total() const;
};

RenderMemory estimateRenderMemory(const Scene& scene);

// Throws InputError (file: the scene's) naming the largest part and --max-memory when the
// render does not fit beside what `budget` has charged.
void requireRenderMemory(const Scene& scene, const MemoryBudget& budget);

}  // namespace rasterpipe
