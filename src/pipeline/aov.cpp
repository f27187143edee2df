#include <rasterpipe/pipeline/aov.hpp>

namespace rasterpipe {

std::optional<Aov> aovNamed(std::string_view name) {
    for (Aov aov : {Aov::Depth, Aov::Normal, Aov::Albedo})
        if (name == aovName(aov)) return aov;
    return std::nullopt;
}

std::filesystem::path aovPath(const std::filesystem::path& output, Aov aov) {
    std::filesystem::path path = output;
    path.replace_filename(output.stem().string() + "." + aovName(aov) + output.extension().string());
    return path;
}

LinearImage renderAov(const Scene& scene, const RenderOptions& options, Aov aov, bool linearFile) {
    Scene unlitScene = scene;  // instances share their meshes: a copy of the list only
    unlitScene.background = {0, 0, 0, 0};
    unlitScene.environmentBackground = false;
    RenderOptions o = options;
    o.observer = nullptr;
    o.measureTimes = false;
    o.rawView = linearFile;
    o.shading.reset();
    o.view.reset();
    switch (aov) {
        case Aov::Depth: o.view = DebugView::Depth; break;
        case Aov::Normal: o.view = DebugView::Normals; break;
        case Aov::Albedo:
            o.shading = ShadingModel::Unlit;
            o.lights = LightSelection::None;
            break;
    }
    return renderScene(unlitScene, o).framebuffer.resolve();
}

}  // namespace rasterpipe
