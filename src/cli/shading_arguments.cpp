#include "shading_arguments.hpp"

#include <cmath>
#include <memory>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>
#include <rasterpipe/scene/environment_light.hpp>

namespace rasterpipe::cli {

namespace {

// The largest |EV| accepted: 2^±64 spans any sensible scene and keeps the scale finite.
constexpr double kMaxExposureEv = 64;

}  // namespace

bool parseShadingOption(const std::string& word, ArgumentCursor& cursor, ShadingArguments& o) {
    if (word == "--lights") {
        const std::string& text = cursor.valueFor(word);
        if (text == "file") o.lights = LightSelection::File;
        else if (text == "default") o.lights = LightSelection::Default;
        else if (text == "none") o.lights = LightSelection::None;
        else throw InputError("", word, "expected file, default or none, got '" + text + "'");
    } else if (word == "--shader") {
        const std::string& text = cursor.valueFor(word);
        if (text == "pbr") o.shader = ShadingModel::MetallicRoughness;
        else if (text == "lambert") o.shader = ShadingModel::Lambert;
        else if (text == "unlit") o.shader = ShadingModel::Unlit;
        else throw InputError("", word, "expected pbr, lambert or unlit, got '" + text + "'");
    } else if (word == "--environment") {
        o.environmentPath = cursor.valueFor(word);
    } else if (word == "--environment-intensity") {
        double v = ArgumentCursor::parseDouble(word, cursor.valueFor(word));
        if (!(v >= 0) || !std::isfinite(v)) throw InputError("", word, "must be a finite number ≥ 0");
        o.environmentIntensity = static_cast<float>(v);
    } else if (word == "--environment-rotation") {
        o.environmentRotationDegrees = ArgumentCursor::parseDouble(word, cursor.valueFor(word));
        if (!std::isfinite(o.environmentRotationDegrees)) throw InputError("", word, "must be a finite number of degrees");
    } else if (word == "--environment-background") {
        o.environmentBackground = true;
    } else if (word == "--tone-mapping") {
        const std::string& text = cursor.valueFor(word);
        bool known = false;
        for (ToneMapper m : {ToneMapper::None, ToneMapper::PbrNeutral, ToneMapper::Aces, ToneMapper::Agx}) {
            if (text == toneMapperName(m)) {
                o.toneMapping = m;
                known = true;
            }
        }
        if (!known) throw InputError("", word, "expected none, pbr-neutral, aces or agx, got '" + text + "'");
    } else if (word == "--exposure") {
        o.exposureEv = ArgumentCursor::parseDouble(word, cursor.valueFor(word));
        if (!(std::abs(o.exposureEv) <= kMaxExposureEv)) throw InputError("", word, "must be within ±64 EV");
    } else {
        return false;
    }
    return true;
}

void applyShadingArguments(const ShadingArguments& arguments, Scene& scene, RenderOptions& options) {
    options.lights = arguments.lights;
    options.shading = arguments.shader;
    if (arguments.environmentBackground && arguments.environmentPath.empty()) {
        throw InputError("", "--environment-background", "needs --environment FILE");
    }
    if (arguments.environmentPath.empty()) return;
    DecodedImage decoded = oiioModule("to read the --environment image").readLinearImageFile(arguments.environmentPath);
    if (decoded.width < 2) throw InputError(arguments.environmentPath, "", "an environment must be at least 2 pixels wide");
    EnvironmentImage image;
    image.width = decoded.width;
    image.height = decoded.height;
    image.texels.resize(static_cast<std::size_t>(decoded.width) * decoded.height);
    for (std::size_t i = 0; i < image.texels.size(); ++i) {
        Vec3f t{decoded.values[i * 3], decoded.values[i * 3 + 1], decoded.values[i * 3 + 2]};
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(t[static_cast<std::size_t>(c)]) || t[static_cast<std::size_t>(c)] < 0) t[static_cast<std::size_t>(c)] = 0;
        }
        image.texels[i] = t;
    }
    scene.environment = std::make_shared<EnvironmentLight>(image, arguments.environmentIntensity,
                                                           static_cast<float>(radians(arguments.environmentRotationDegrees)));
    scene.environmentBackground = arguments.environmentBackground;
}

}  // namespace rasterpipe::cli
