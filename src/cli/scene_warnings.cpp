#include "scene_warnings.hpp"

#include <iostream>

namespace rasterpipe::cli {

void printSceneWarnings(const std::string& command, const Scene& scene) {
    for (const std::string& warning : scene.warnings) std::cerr << "rasterpipe " << command << ": warning: " << warning << "\n";
}

void printRenderWarnings(const std::string& command, const Scene& scene, const PipelineCounts& counts) {
    if (counts.primitivesNonFinite == 0) return;
    std::cerr << "rasterpipe " << command << ": warning: " << scene.sourcePath << ": " << counts.primitivesNonFinite
              << (counts.primitivesNonFinite == 1 ? " triangle, line or point was" : " triangles, lines or points were")
              << " not drawn: a vertex became non-finite (NaN or infinity) through its transforms"
                 " (docs/reliability.md, \"Non-finite numbers\")\n";
}

}  // namespace rasterpipe::cli
