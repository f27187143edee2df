#include "arguments.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <system_error>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

namespace rasterpipe::cli {

namespace {

constexpr double kBytesPerMebibyte = 1024.0 * 1024.0;  // --max-input-size is in MiB

}  // namespace

CLI::Option* addValueOption(CLI::App& command, const std::string& names, const std::string& valueName,
                            const std::string& description,
                            std::function<void(const std::string& option, const std::string& text)> take) {
    // The option's own long name for messages, known only once it exists.
    auto name = std::make_shared<std::string>();
    CLI::Option* option = command.add_option(
        names,
        [name, take = std::move(take)](const CLI::results_t& words) {
            take(*name, words.empty() ? std::string() : words.back());
            return true;
        },
        description);
    *name = option->get_name();
    // trigger_on_parse: the callback runs for every occurrence, in command-line order.
    option->type_name(valueName)->expected(1)->trigger_on_parse();
    return option;
}

CLI::Option* addValueOption(CLI::App& command, const std::string& names, const std::string& valueName,
                            const std::string& description, std::string& target) {
    return addValueOption(command, names, valueName, description,
                          [&target](const std::string&, const std::string& text) { target = text; });
}

CLI::Option* addValueOption(CLI::App& command, const std::string& names, const std::string& valueName,
                            const std::string& description, std::optional<std::string>& target) {
    return addValueOption(command, names, valueName, description,
                          [&target](const std::string&, const std::string& text) { target = text; });
}

CLI::Option* addFlag(CLI::App& command, const std::string& names, const std::string& description, bool& target) {
    return command.add_flag_function(names, [&target](std::int64_t) { target = true; }, description);
}

CLI::Option* addScenePositional(CLI::App& command, std::string& path) {
    return addValueOption(command, "SCENE", "",
                          "a JSON scene (.json, docs/scene-format.md) or a glTF 2.0 file (.gltf, .glb)", path);
}

void rejectExtraWords(const CLI::App& command, const std::string& commandName, const std::string& what) {
    for (const std::string& word : command.remaining()) {
        if (word.size() > 1 && word[0] == '-' && !(word[1] >= '0' && word[1] <= '9')) {
            throw InputError("", word, "unknown option (see 'rasterpipe " + commandName + " --help')");
        }
        throw InputError("", word, "unexpected argument: " + what);
    }
}

void addImageSizeOptions(CLI::App& command, ImageSizeOverride& size) {
    const std::string dimension = "1.." + std::to_string(kMaxImageDimension);
    // --resolution says what --width and --height say: giving both kinds is refused whatever
    // their order (each callback sees whether the other kind came first).
    struct Given {
        bool resolution = false, widthOrHeight = false;
    };
    auto given = std::make_shared<Given>();
    auto conflict = [](const std::string& option) {
        throw InputError("", option, "conflicts with " + std::string(option == "--resolution" ? "--width/--height" : "--resolution") +
                                         ": give --resolution WxH or --width/--height, not both");
    };
    addValueOption(command, "--width", "W",
                   "image width in pixels (" + dimension + "); giving only one of --width and --height\n"
                   "keeps the scene's aspect ratio",
                   [&size, given, conflict](const std::string& option, const std::string& text) {
                       if (given->resolution) conflict(option);
                       given->widthOrHeight = true;
                       size.width = parseImageDimension(option, text);
                   })
        ->group(kSceneGroup);
    addValueOption(command, "--height", "H", "image height in pixels (" + dimension + ")",
                   [&size, given, conflict](const std::string& option, const std::string& text) {
                       if (given->resolution) conflict(option);
                       given->widthOrHeight = true;
                       size.height = parseImageDimension(option, text);
                   })
        ->group(kSceneGroup);
    addValueOption(command, "--resolution", "WxH", "width and height at once (800x600); instead of --width and --height",
                   [&size, given, conflict](const std::string& option, const std::string& text) {
                       if (given->widthOrHeight) conflict(option);
                       given->resolution = true;
                       const std::size_t x = text.find_first_of("xX");
                       if (x == std::string::npos) throw InputError("", option, "expected WxH (800x600), got '" + text + "'");
                       size.width = parseImageDimension(option, text.substr(0, x));
                       size.height = parseImageDimension(option, text.substr(x + 1));
                   })
        ->group(kSceneGroup);
    addValueOption(command, "--samples", "N", "samples per pixel: 1 (no anti-aliasing), 2, 4, 8 or 16",
                   [&size](const std::string& option, const std::string& text) {
                       size.samples = parsePositiveInt(option, text);
                       if (!isSupportedSampleCount(*size.samples)) throw InputError("", option, "must be 1, 2, 4, 8 or 16");
                   })
        ->group(kSceneGroup);
}

void addGltfChoiceOptions(CLI::App& command, GltfLoadOptions& gltf) {
    addValueOption(command, "--scene", "N", "glTF: use scene N instead of the default scene",
                   [&gltf](const std::string& option, const std::string& text) {
                       gltf.sceneIndex = text == "0" ? 0 : parsePositiveInt(option, text);
                   })
        ->group(kSceneGroup);
    addValueOption(command, "--camera", "N|NAME", "glTF: use camera N (index) or NAME instead of the first one", gltf.camera)
        ->group(kSceneGroup);
}

void addAnimationOptions(CLI::App& command, AnimationChoice& choice) {
    addValueOption(command, "--animation", "N|NAME|all",
                   "the animations to play: glTF animation N or NAME, or all of them\n"
                   "together (default); a JSON scene's tracks are animation 0",
                   [&choice](const std::string& option, const std::string& text) {
                       if (text.empty()) throw InputError("", option, "expected an index, a name or all");
                       choice.animation = text;
                   })
        ->group(kSceneGroup);
    addValueOption(command, "--time", "T",
                   "pose the scene at T seconds (default 0); before the first key and\n"
                   "after the last the animation holds its end values",
                   [&choice](const std::string& option, const std::string& text) { choice.time = parseDouble(option, text); })
        ->group(kSceneGroup);
}

void addInputOptions(CLI::App& command, InputPolicy& input, std::optional<std::uint64_t>& maxMemory) {
    addValueOption(command, "--allow-outside", "PATH",
                   "let scene files name files inside PATH (a folder or a file) even\n"
                   "though it lies outside their own folder (repeatable; by default a\n"
                   "file may name only files in its own folder: docs/reliability.md)",
                   [&input](const std::string& option, const std::string& path) {
                       std::error_code error;
                       if (path.empty() || !std::filesystem::exists(path, error)) {
                           throw InputError("", option, "no such file or folder: '" + path + "'");
                       }
                       input.confinement.allowOutside.emplace_back(path);
                   })
        ->group(kInputGroup);
    addValueOption(command, "--max-memory", "SIZE",
                   "refuse (exit 2) input whose loading and rendering would take more\n"
                   "than SIZE bytes (512M, 4G, 1.5GiB; default 3/4 of the physical\n"
                   "memory, docs/reliability.md, \"Limits\")",
                   [&maxMemory](const std::string& option, const std::string& text) { maxMemory = parseByteSize(option, text); })
        ->group(kInputGroup);
    addValueOption(command, "--max-input-size", "MiB",
                   "refuse (exit 2) a SCENE file larger than MiB mebibytes (2^20 bytes;\n"
                   "a decimal number: 0.5, 64); default: no limit but --max-memory",
                   [&input](const std::string& option, const std::string& text) {
                       const double mebibytes = parseDouble(option, text);
                       if (!(mebibytes > 0 && mebibytes < 1e12)) throw InputError("", option, "must be a positive number of MiB, got " + text);
                       input.maxInputFileBytes = static_cast<std::uint64_t>(mebibytes * kBytesPerMebibyte);
                   })
        ->group(kInputGroup);
}

void addSceneOptions(CLI::App& command, SceneArguments& scene) {
    addScenePositional(command, scene.path);
    addImageSizeOptions(command, scene.size);
    addGltfChoiceOptions(command, scene.gltf);
    addAnimationOptions(command, scene.animation);
    addInputOptions(command, scene.gltf.input, scene.maxMemory);
}

void addThreadsOption(CLI::App& command, const std::string& description, std::function<void(int)> take) {
    addValueOption(command, "--threads", "N", description,
                   [take = std::move(take)](const std::string& option, const std::string& text) {
                       take(parseThreadCount(option, text));
                   })
        ->group(kBackendGroup);
}

void addBackendOptions(CLI::App& command, BackendOptions& options) {
    addChoiceOption<RasterBackendKind>(command, "--backend",
                                       "the rasterizer: tiled (default) bins triangles into tiles and\n"
                                       "rasterizes them in parallel; reference walks each triangle's\n"
                                       "bounding box, one at a time: the definition the tiled one is\n"
                                       "checked against (docs/performance.md)",
                                       {{"reference", RasterBackendKind::Reference}, {"tiled", RasterBackendKind::Tiled}},
                                       [&options](RasterBackendKind kind) { options.backend = kind; })
        ->group(kBackendGroup);
    addThreadsOption(command, "use at most N threads (1.." + std::to_string(kMaxThreads) + "; default: every core)",
                     [&options](int threads) { options.threads = threads; });
    addChoiceOption<bool>(command, "--hidden-surface-removal",
                          "tiled: shade only the fragments of opaque draws that stay\n"
                          "visible (default on; the picture is the same either way, off\n"
                          "measures shading every fragment, docs/performance.md)",
                          {{"on", true}, {"off", false}}, [&options](bool on) { options.hideSurfaces = on; })
        ->group(kBackendGroup);
}

void addTextureLodOption(CLI::App& command, TextureLodRule& rule) {
    std::vector<std::pair<std::string, TextureLodRule>> rules;
    for (TextureLodRule r : {TextureLodRule::PerPixel, TextureLodRule::PerQuad, TextureLodRule::Llvmpipe}) {
        rules.emplace_back(textureLodRuleName(r), r);
    }
    addChoiceOption<TextureLodRule>(command, "--texture-lod",
                                    "how a texture's level of detail is chosen: llvmpipe (default)\n"
                                    "once per 2x2 pixel quad with Mesa llvmpipe's log2 approximation,\n"
                                    "so that --samples 1 renders match llvmpipe pixel for pixel; quad\n"
                                    "the same with an exact log2, as GPUs do; pixel by the GL formula\n"
                                    "from each pixel's own derivatives (docs/scene-format.md)",
                                    std::move(rules), [&rule](TextureLodRule r) { rule = r; });
}

MemoryBudget makeMemoryBudget(const std::optional<std::uint64_t>& maxMemory) {
    return MemoryBudget(maxMemory.value_or(defaultMemoryLimit()));
}

int parsePositiveInt(const std::string& option, const std::string& text) {
    int value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value <= 0) {
        throw InputError("", option, "expected a positive integer, got '" + text + "'");
    }
    return value;
}

int parseImageDimension(const std::string& option, const std::string& text) {
    int value = parsePositiveInt(option, text);
    if (value > kMaxImageDimension) {
        throw InputError("", option, "must be at most " + std::to_string(kMaxImageDimension) + ", got " + text);
    }
    return value;
}

double parseFramesPerSecond(const std::string& option, const std::string& text) {
    const double fps = parseDouble(option, text);
    if (!(fps > 0 && fps <= kMaxFramesPerSecond)) throw InputError("", option, "must be above 0 and at most 1000");
    return fps;
}

int parseThreadCount(const std::string& option, const std::string& text) {
    int value = parsePositiveInt(option, text);
    if (value > kMaxThreads) {
        throw InputError("", option, "must be at most " + std::to_string(kMaxThreads) + ", got " + text);
    }
    return value;
}

double parseDouble(const std::string& option, const std::string& text) {
    char* end = nullptr;
    double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
        throw InputError("", option, "expected a finite number, got '" + text + "'");
    }
    return value;
}

}  // namespace rasterpipe::cli
