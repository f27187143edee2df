#include "arguments.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

namespace rasterpipe::cli {

bool wantsHelp(const std::vector<std::string>& words) {
    for (const std::string& w : words)
        if (w == "--help" || w == "-h") return true;
    return false;
}

const std::string& ArgumentCursor::valueFor(const std::string& option) {
    if (done()) throw InputError("", option, "expects a value");
    return next();
}

bool ArgumentCursor::takeInputArgument(const std::string& word, InputPolicy& input, std::optional<std::uint64_t>& maxMemory) {
    if (word == "--allow-outside") {
        const std::string& path = valueFor(word);
        std::error_code error;
        if (path.empty() || !std::filesystem::exists(path, error)) throw InputError("", word, "no such file or folder: '" + path + "'");
        input.confinement.allowOutside.emplace_back(path);
    } else if (word == "--max-memory") {
        maxMemory = parseByteSize(word, valueFor(word));
    } else {
        return false;
    }
    return true;
}

MemoryBudget makeMemoryBudget(const std::optional<std::uint64_t>& maxMemory) {
    return MemoryBudget(maxMemory.value_or(defaultMemoryLimit()));
}

bool ArgumentCursor::takeSceneArgument(const std::string& word, SceneArguments& scene) {
    if (takeInputArgument(word, scene.gltf.input, scene.maxMemory)) {
    } else if (word == "--width") {
        scene.size.width = parseImageDimension(word, valueFor(word));
    } else if (word == "--height") {
        scene.size.height = parseImageDimension(word, valueFor(word));
    } else if (word == "--samples") {
        scene.size.samples = parsePositiveInt(word, valueFor(word));
        if (!isSupportedSampleCount(*scene.size.samples)) throw InputError("", word, "must be 1, 2, 4, 8 or 16");
    } else if (word == "--scene") {
        const std::string& text = valueFor(word);
        scene.gltf.sceneIndex = text == "0" ? 0 : parsePositiveInt(word, text);
    } else if (word == "--camera") {
        scene.gltf.camera = valueFor(word);
    } else if (parseAnimationOption(word, *this, scene.animation)) {
    } else if (!word.empty() && word[0] == '-') {
        return false;
    } else if (scene.path.empty()) {
        scene.path = word;
    } else {
        throw InputError("", word, "unexpected argument: only one scene at a time");
    }
    return true;
}

int ArgumentCursor::parsePositiveInt(const std::string& option, const std::string& text) {
    int value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value <= 0) {
        throw InputError("", option, "expected a positive integer, got '" + text + "'");
    }
    return value;
}

int ArgumentCursor::parseImageDimension(const std::string& option, const std::string& text) {
    int value = parsePositiveInt(option, text);
    if (value > kMaxImageDimension) {
        throw InputError("", option, "must be at most " + std::to_string(kMaxImageDimension) + ", got " + text);
    }
    return value;
}

TextureLodRule ArgumentCursor::parseTextureLodRule(const std::string& option, const std::string& text) {
    for (TextureLodRule rule : {TextureLodRule::PerPixel, TextureLodRule::PerQuad, TextureLodRule::Llvmpipe})
        if (text == textureLodRuleName(rule)) return rule;
    throw InputError("", option, "expected pixel, quad or llvmpipe, got '" + text + "'");
}

RasterBackendKind ArgumentCursor::parseRasterBackend(const std::string& option, const std::string& text) {
    if (auto kind = parseRasterBackendName(text)) return *kind;
    throw InputError("", option, "expected reference or tiled, got '" + text + "'");
}

int ArgumentCursor::parseThreadCount(const std::string& option, const std::string& text) {
    int value = parsePositiveInt(option, text);
    if (value > kMaxThreads) {
        throw InputError("", option, "must be at most " + std::to_string(kMaxThreads) + ", got " + text);
    }
    return value;
}

bool parseAnimationOption(const std::string& word, ArgumentCursor& cursor, AnimationChoice& choice) {
    if (word == "--animation") {
        const std::string& text = cursor.valueFor(word);
        if (text.empty()) throw InputError("", word, "expected an index, a name or all");
        choice.animation = text;
    } else if (word == "--time") {
        choice.time = ArgumentCursor::parseDouble(word, cursor.valueFor(word));
    } else {
        return false;
    }
    return true;
}

bool parseBackendOption(const std::string& word, ArgumentCursor& cursor, BackendOptions& options) {
    if (word == "--backend") {
        options.backend = ArgumentCursor::parseRasterBackend(word, cursor.valueFor(word));
    } else if (word == "--threads") {
        options.threads = ArgumentCursor::parseThreadCount(word, cursor.valueFor(word));
    } else if (word == "--hidden-surface-removal") {
        const std::string value = cursor.valueFor(word);
        if (value != "on" && value != "off") throw InputError("", word, "expected on or off, got '" + value + "'");
        options.hideSurfaces = value == "on";
    } else {
        return false;
    }
    return true;
}

double ArgumentCursor::parseDouble(const std::string& option, const std::string& text) {
    char* end = nullptr;
    double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
        throw InputError("", option, "expected a finite number, got '" + text + "'");
    }
    return value;
}

}  // namespace rasterpipe::cli
