#include <rasterpipe/pipeline/render_memory.hpp>

#include <algorithm>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/io/memory_budget.hpp>
#include <rasterpipe/pipeline/eye_to_clip.hpp>
#include <rasterpipe/pipeline/object_to_world.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/pipeline/world_to_eye.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

namespace rasterpipe {

namespace {

// A screen triangle is gathered twice (the parallel pieces and the instance's list); the
// tiled back end keeps one setup per triangle and, in its bins, a 32-bit index per tile a
// triangle touches (four, on average, counted generously).
constexpr std::uint64_t kBytesPerTriangle = 2 * sizeof(ScreenTriangle) + sizeof(TriangleSetup) + 4 * sizeof(std::uint32_t);
// World, eye and clip vertices are alive together while the vertex stages run.
constexpr std::uint64_t kBytesPerVertex = sizeof(WorldSpaceVertex) + sizeof(EyeSpaceVertex) + sizeof(ClipSpaceVertex);

}  // namespace

std::uint64_t RenderMemory::total() const { return addBytes(addBytes(framebuffer, output), geometry); }

RenderMemory estimateRenderMemory(const Scene& scene) {
    RenderMemory m;
    const std::uint64_t pixels = multiplyBytes(static_cast<std::uint64_t>(std::max(scene.width, 0)),
                                               static_cast<std::uint64_t>(std::max(scene.height, 0)));
    m.framebuffer = multiplyBytes(multiplyBytes(pixels, static_cast<std::uint64_t>(std::max(scene.samples, 1))),
                                  kFramebufferBytesPerSample);
    // The resolved image (linear RGBA float) and the 8-bit one (at most 4 channels).
    m.output = multiplyBytes(pixels, sizeof(Vec4f) + 4);
    for (const MeshInstance& instance : scene.instances) {
        if (!instance.mesh) continue;
        const std::uint64_t primitives = instance.mesh->indices.size();  // ≥ triangles: counted generously
        m.geometry = std::max(m.geometry, addBytes(multiplyBytes(instance.mesh->vertices.size(), kBytesPerVertex),
                                                   multiplyBytes(primitives, kBytesPerTriangle / 3 + 1)));
    }
    return m;
}

void requireRenderMemory(const Scene& scene, const MemoryBudget& budget) {
    const RenderMemory m = estimateRenderMemory(scene);
    const std::string what = "rendering " + std::to_string(scene.width) + " × " + std::to_string(scene.height) + " pixels × " +
                             std::to_string(scene.samples) + (scene.samples == 1 ? " sample" : " samples") + " (framebuffer " +
                             formatBytes(m.framebuffer) + ", output images " + formatBytes(m.output) + ", geometry " +
                             formatBytes(m.geometry) + ")";
    budget.require(m.total(), what, scene.sourcePath, "");
}

}  // namespace rasterpipe
