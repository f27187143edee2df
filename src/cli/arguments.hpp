// A small cursor over a subcommand's words, shared by every command so that option
// handling and its error messages read the same everywhere. Errors are InputErrors with an
// empty file name ("--width: expected a positive integer, got 'abc'").
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/io/memory_budget.hpp>
#include <rasterpipe/raster/backend_factory.hpp>
#include <rasterpipe/scene/scene_file.hpp>
#include <rasterpipe/scene/texture.hpp>

namespace rasterpipe::cli {

// True when the words ask for help (--help or -h anywhere), which wins over everything else.
bool wantsHelp(const std::vector<std::string>& words);

// The most threads --threads accepts: far above any machine this runs on, low enough that a
// typo cannot ask oneTBB for a million threads.
inline constexpr int kMaxThreads = 1024;

// The words every command that loads a SCENE shares: the scene itself (the one word that is
// not an option), --width, --height, --samples (loadSceneFile's ImageSizeOverride), for
// glTF files --scene N and --camera N|NAME, and the input policy's --allow-outside PATH
// (into gltf.input) and --max-memory SIZE (docs/reliability.md).
struct SceneArguments {
    std::string path;
    ImageSizeOverride size;
    GltfLoadOptions gltf;
    std::optional<std::uint64_t> maxMemory;  // --max-memory; defaultMemoryLimit() otherwise
    AnimationChoice animation;  // --animation N|NAME|all, --time T
};

// The help text of --allow-outside and --max-memory, the same for every command.
inline constexpr const char* kInputOptionsUsage =
    R"(  --allow-outside PATH     let scene files name files inside PATH (a folder or a file) even
                           though it lies outside their own folder (repeatable; by default a
                           file may name only files in its own folder: docs/reliability.md)
  --max-memory SIZE        refuse (exit 2) input whose loading and rendering would take more
                           than SIZE bytes (512M, 4G, 1.5GiB; default 3/4 of the physical
                           memory, docs/reliability.md, "Limits")
)";

class ArgumentCursor {
public:
    explicit ArgumentCursor(const std::vector<std::string>& words) : words_(words) {}

    bool done() const { return index_ >= words_.size(); }
    const std::string& peek() const { return words_[index_]; }
    const std::string& next() { return words_[index_++]; }

    // The value after an option such as "-o OUT.png"; throws when it is missing.
    const std::string& valueFor(const std::string& option);

    // Takes `word` (and the value after it) into `scene` when it is one of SceneArguments'
    // words; false for any other option. Throws for a bad value and for a second scene.
    bool takeSceneArgument(const std::string& word, SceneArguments& scene);

    // --allow-outside PATH (PATH must exist) and --max-memory SIZE alone: takeSceneArgument
    // calls it, and `render`, which parses the scene's other words itself.
    bool takeInputArgument(const std::string& word, InputPolicy& input, std::optional<std::uint64_t>& maxMemory);

    // Parsers for option values; each throws an InputError naming `option`.
    static int parsePositiveInt(const std::string& option, const std::string& text);
    static double parseDouble(const std::string& option, const std::string& text);
    // A positive integer of at most kMaxImageDimension (raster/fixed_point.hpp).
    static int parseImageDimension(const std::string& option, const std::string& text);
    // --texture-lod: pixel, quad or llvmpipe.
    static TextureLodRule parseTextureLodRule(const std::string& option, const std::string& text);
    // --backend: reference or tiled (raster/backend_factory.hpp).
    static RasterBackendKind parseRasterBackend(const std::string& option, const std::string& text);
    // --threads: a positive integer of at most kMaxThreads.
    static int parseThreadCount(const std::string& option, const std::string& text);

private:
    const std::vector<std::string>& words_;
    std::size_t index_ = 0;
};

// The options every rendering command takes: --backend tiled|reference and --threads N.
struct BackendOptions {
    RasterBackendKind backend = kDefaultRasterBackend;
    int threads = 0;  // 0: every core
    bool hideSurfaces = true;  // --hidden-surface-removal
};

// The help text of BackendOptions, the same for every command.
inline constexpr const char* kBackendOptionsUsage =
    R"(  --backend tiled|reference
                           the rasterizer: tiled (default) bins triangles into tiles and
                           rasterizes them in parallel; reference walks each triangle's
                           bounding box, one at a time: the definition the tiled one is
                           checked against (docs/performance.md)
  --threads N              use at most N threads (default: every core)
  --hidden-surface-removal on|off
                           tiled: shade only the fragments of opaque draws that stay
                           visible (default on; the picture is the same either way, off
                           measures shading every fragment, docs/performance.md)
)";

// The help text of --animation and --time, the same for every command that loads a scene.
inline constexpr const char* kAnimationOptionsUsage =
    R"(  --animation N|NAME|all   the animations to play: glTF animation N or NAME, or all of them
                           together (default); a JSON scene's tracks are animation 0
  --time T                 pose the scene at T seconds (default 0); before the first key and
                           after the last the animation holds its end values
)";

// Consumes --animation or --time (and its value); false for any other word.
bool parseAnimationOption(const std::string& word, ArgumentCursor& cursor, AnimationChoice& choice);

// Consumes `word` (and its value) when it is one of BackendOptions; false otherwise.
bool parseBackendOption(const std::string& word, ArgumentCursor& cursor, BackendOptions& options);

// The budget of a command: --max-memory when given, defaultMemoryLimit() otherwise.
MemoryBudget makeMemoryBudget(const std::optional<std::uint64_t>& maxMemory);

}  // namespace rasterpipe::cli
