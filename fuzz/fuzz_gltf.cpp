// Fuzz target: the glTF loader — .gltf text, .glb binary and the images inside them (PNG
// through libpng, other formats through the OpenImageIO module's decoder) — must turn any
// byte string into a Scene or an InputError, never a crash, a hang or an out-of-bounds
// access. An input that starts with the GLB magic "glTF" is loaded as a .glb, any other as
// a .gltf. Accepted scenes are rendered at 16 × 12 so that what the loader lets through, the
// pipeline survives too.
//
// Built with libFuzzer (RASTERPIPE_BUILD_FUZZERS=ON) and as a replay driver that runs
// fuzz/corpus/gltf and fuzz/regressions/gltf under ctest (fuzz/CMakeLists.txt).
#include <cstdint>
#include <cstring>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "fuzz_scratch_file.hpp"

namespace {

constexpr std::size_t kMaxRenderedTriangles = 200000;  // valid but slow: not what this target looks for

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const rasterpipe::ThreadLimit oneThread(1);  // tiny frames: workers cost more than they do
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const auto path = rasterpipe::fuzz::writeScratchFile(binary ? "fuzz.glb" : "fuzz.gltf", data, size);
    try {
        rasterpipe::Scene scene = rasterpipe::loadSceneFile(path, {}, {16, 12, std::nullopt});
        std::size_t triangles = 0;
        for (const auto& instance : scene.instances) triangles += instance.mesh->indices.size() / 3;
        if (triangles > kMaxRenderedTriangles) return 0;
        (void)rasterpipe::renderScene(scene);
    } catch (const rasterpipe::InputError&) {
        // The expected outcome for most inputs.
    }
    return 0;
}
