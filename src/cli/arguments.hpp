// The options that many commands share, defined once on top of CLI11 so that every command
// spells, documents and checks them the same way: the scene and its size (--width, --height,
// --samples, --scene, --camera), the animation (--animation, --time), the input policy
// (--allow-outside, --max-memory), the back end (--backend, --threads,
// --hidden-surface-removal), and the value parsers behind them.
//
// Implements: addValueOption, the one way an option with a value is declared: its callback runs
// as the word is parsed (in command-line order, so the first bad word is the one reported; the
// last of repeated words wins, as before), and a bad value throws InputError("", "--width",
// "expected a positive integer, got 'abc'"), which main() prints with exit code 2.
// Does not implement: the shading options (shading_arguments.hpp), --quiet/--verbose
// (verbosity.hpp), or a command's own options (command_<name>.cpp).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/memory_budget.hpp>
#include <rasterpipe/raster/backend_factory.hpp>
#include <rasterpipe/scene/scene_file.hpp>
#include <rasterpipe/scene/texture.hpp>

namespace rasterpipe::cli {

// The most threads --threads accepts: far above any machine this runs on, low enough that a
// typo cannot ask oneTBB for a million threads.
inline constexpr int kMaxThreads = 1024;

// The help groups, so that every command's --help lists shared options under the same titles.
inline constexpr const char* kSceneGroup = "Scene";
inline constexpr const char* kInputGroup = "Input limits (docs/reliability.md)";
inline constexpr const char* kBackendGroup = "Rasterizer";
inline constexpr const char* kShadingGroup = "Lighting and shading (docs/shading.md)";

// Declares `names` ("-o,--output") taking one value shown as `valueName`; `take` receives the
// option's long name and the word, and throws InputError for a bad value.
CLI::Option* addValueOption(CLI::App& command, const std::string& names, const std::string& valueName,
                            const std::string& description,
                            std::function<void(const std::string& option, const std::string& text)> take);

// The same for a plain string value (a path, a name): stored as given.
CLI::Option* addValueOption(CLI::App& command, const std::string& names, const std::string& valueName,
                            const std::string& description, std::string& target);
CLI::Option* addValueOption(CLI::App& command, const std::string& names, const std::string& valueName,
                            const std::string& description, std::optional<std::string>& target);

// An option whose value is one of a fixed list of words: shown as "a|b|c" in the help (and
// offered by the completion), refused otherwise with "expected a, b or c, got 'x'". `take`
// receives the value that goes with the word.
template <typename Value>
CLI::Option* addChoiceOption(CLI::App& command, const std::string& names, const std::string& description,
                             std::vector<std::pair<std::string, Value>> choices, std::function<void(Value)> take) {
    std::string typeName, expected;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        typeName += (i == 0 ? "" : "|") + choices[i].first;
        expected += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
    }
    return addValueOption(command, names, typeName, description,
                          [choices = std::move(choices), take = std::move(take), expected](const std::string& option,
                                                                                          const std::string& text) {
                              for (const auto& [word, value] : choices) {
                                  if (word == text) return take(value);
                              }
                              throw InputError("", option, "expected " + expected + ", got '" + text + "'");
                          });
}

// A flag without a value.
CLI::Option* addFlag(CLI::App& command, const std::string& names, const std::string& description, bool& target);

// The scene's file name, the command's one positional word. A second one is refused
// ("unexpected argument: only one scene at a time") by rejectExtraWords.
CLI::Option* addScenePositional(CLI::App& command, std::string& path);

// Throws InputError for the words CLI11 left over (commands allow extras so that the message
// is ours): "--fast: unknown option (see 'rasterpipe bench --help')" for an option, and
// "WORD: unexpected argument: `what`" for any other word.
void rejectExtraWords(const CLI::App& command, const std::string& commandName, const std::string& what);

// --width, --height (1..kMaxImageDimension), --resolution WxH (both at once; refused beside
// either of them) and --samples (1, 2, 4, 8, 16) into `size`.
void addImageSizeOptions(CLI::App& command, ImageSizeOverride& size);

// --scene N and --camera N|NAME (glTF) into `gltf`.
void addGltfChoiceOptions(CLI::App& command, GltfLoadOptions& gltf);

// --animation N|NAME|all and --time T.
void addAnimationOptions(CLI::App& command, AnimationChoice& choice);

// --allow-outside PATH (repeatable; PATH must exist), --max-memory SIZE and
// --max-input-size MiB (InputPolicy::maxInputFileBytes).
void addInputOptions(CLI::App& command, InputPolicy& input, std::optional<std::uint64_t>& maxMemory);

// The options every command that loads a SCENE shares: the scene itself (the one positional
// word), addImageSizeOptions, addGltfChoiceOptions, addAnimationOptions and addInputOptions.
struct SceneArguments {
    std::string path;
    ImageSizeOverride size;
    GltfLoadOptions gltf;
    std::optional<std::uint64_t> maxMemory;  // --max-memory; defaultMemoryLimit() otherwise
    AnimationChoice animation;  // --animation N|NAME|all, --time T
};
void addSceneOptions(CLI::App& command, SceneArguments& scene);

// The options every rendering command takes: --backend tiled|reference, --threads N and
// --hidden-surface-removal on|off.
struct BackendOptions {
    RasterBackendKind backend = kDefaultRasterBackend;
    int threads = 0;  // 0: every core
    bool hideSurfaces = true;  // --hidden-surface-removal
};
void addBackendOptions(CLI::App& command, BackendOptions& options);
// --threads N alone (the llvmpipe comparator gives it its own meaning).
void addThreadsOption(CLI::App& command, const std::string& description, std::function<void(int)> take);

// --texture-lod llvmpipe|quad|pixel.
void addTextureLodOption(CLI::App& command, TextureLodRule& rule);

// The budget of a command: --max-memory when given, defaultMemoryLimit() otherwise.
MemoryBudget makeMemoryBudget(const std::optional<std::uint64_t>& maxMemory);

// Parsers for option values; each throws an InputError naming `option`.
int parsePositiveInt(const std::string& option, const std::string& text);
double parseDouble(const std::string& option, const std::string& text);
// A positive integer of at most kMaxImageDimension (raster/fixed_point.hpp).
int parseImageDimension(const std::string& option, const std::string& text);
// --fps: above 0 and at most kMaxFramesPerSecond (animate, turntable).
inline constexpr double kMaxFramesPerSecond = 1000;  // more is a typo
double parseFramesPerSecond(const std::string& option, const std::string& text);
// --threads: a positive integer of at most kMaxThreads.
int parseThreadCount(const std::string& option, const std::string& text);

}  // namespace rasterpipe::cli
