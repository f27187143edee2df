// The pictures of `rasterpipe stages`: one per space of the pipeline, each drawn by
// rasterpipe's own pipeline (scenes of lines and flat triangles rendered with renderScene,
// outlines rasterized by the reference back end) and labelled with the built-in font.
//
// Implements:
// - world space seen from an overview camera that shows the eye (its axes) and its view
//   frustum (truncated where the scene ends when the far plane is far or infinite), with the
//   world axes at the origin;
// - eye space: the same scene in eye coordinates (the eye at the origin looking down −z),
//   from the side, with the eye axes;
// - the NDC cube: what survived clipping, divided by w, in the objects' colours, and the
//   parts clipping removed in a second colour (those in front of the eye; what lies behind
//   the eye has no NDC image). Drawn with z mirrored so that the near face (z = −1) is the
//   front, as in the final image;
// - screen space: the final image with the outline of every rasterized triangle (fan piece)
//   and of culled ones in a second colour.
// Does not implement: pictures of line or point meshes' clipping (they are drawn, not cut).
#pragma once

#include <string>
#include <vector>

#include <rasterpipe/debug/stage_recorder.hpp>
#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/image/tone_mapping.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::debug {

struct StagePicture {
    std::string fileName;  // "1-world.png", …
    Srgb8Image image;
};

// `scene` is drawn at its own width, height and samples; `recording` is what rendering it
// with a StageRecorder produced, and `finalImage` that render's framebuffer, shown in the
// screen-space picture after `exposureEv` and `toneMapper` (render's --exposure and
// --tone-mapping; applied per sample, before the outlines are drawn over it).
std::vector<StagePicture> makeStagePictures(const Scene& scene, const StageRecording& recording,
                                            const Framebuffer& finalImage, ToneMapper toneMapper = ToneMapper::None,
                                            double exposureEv = 0);

}  // namespace rasterpipe::debug
