// The one way every command reports what a scene file could not fully honour
// (docs/reliability.md, "Warnings"): the loaders' Scene::warnings ("FILE: PLACE: PROBLEM"),
// then what the render dropped (PipelineCounts::primitivesNonFinite), each line once, as
// "rasterpipe COMMAND: warning: …" on stderr. A warning never changes the exit code.
// Does not implement: suppressing warnings (--quiet silences the success line only).
#pragma once

#include <string>

#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::cli {

void printSceneWarnings(const std::string& command, const Scene& scene);

// Once per render: triangles, lines and points the pipeline's finite guard dropped.
void printRenderWarnings(const std::string& command, const Scene& scene, const PipelineCounts& counts);

}  // namespace rasterpipe::cli
