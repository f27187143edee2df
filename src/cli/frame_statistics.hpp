// `--stats` on render and bench: where a frame's time went, stage by stage, and honest counts
// of what each stage did with the triangles and fragments.
#pragma once

#include <ostream>

#include <rasterpipe/pipeline/render.hpp>

namespace rasterpipe::cli {

// The stages after rendering, timed by the command (milliseconds; 0 when not run).
struct OutputTimes {
    double resolveMs = 0;  // samples → pixels
    double encodeMs = 0;   // linear → 8-bit sRGB
    double writeMs = 0;    // PNG file
};

// Prints three lines: stage times, triangle counts, fragment counts.
void printFrameStatistics(std::ostream& out, const PipelineCounts& counts, const FrontEndTimes& times,
                          const OutputTimes& output);
inline void printFrameStatistics(std::ostream& out, const RenderResult& frame, const OutputTimes& output) {
    printFrameStatistics(out, frame.counts, frame.times, output);
}

}  // namespace rasterpipe::cli
