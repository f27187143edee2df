// Fuzz target: the JSON scene loader must turn any byte string into a Scene or an
// InputError, never a crash, a hang or an out-of-bounds access. Accepted scenes are also
// rendered at 16 × 12 so that whatever the loader lets through, the pipeline survives.
//
// Built two ways (fuzz/CMakeLists.txt): with clang's libFuzzer (RASTERPIPE_BUILD_FUZZERS=ON),
// and always as a replay driver that runs every file of fuzz/corpus/json_scene under ctest.
#include <cstddef>
#include <cstdint>
#include <string>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/json_scene.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const rasterpipe::ThreadLimit oneThread(1);  // tiny frames: workers cost more than they do
    std::string text(reinterpret_cast<const char*>(data), size);
    try {
        rasterpipe::Scene scene = rasterpipe::parseJsonScene(text, "fuzz.json");
        std::size_t triangles = 0;
        for (const auto& instance : scene.instances) triangles += instance.mesh->indices.size() / 3;
        if (triangles > 200000) return 0;  // valid but slow: not what this target looks for
        scene.width = 16;
        scene.height = 12;
        (void)rasterpipe::renderScene(scene);
    } catch (const rasterpipe::InputError&) {
        // The expected outcome for most inputs.
    }
    return 0;
}
