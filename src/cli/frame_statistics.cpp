#include "frame_statistics.hpp"

#include <cstdio>
#include <string>

namespace rasterpipe::cli {

namespace {

std::string milliseconds(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", ms);
    return text;
}

}  // namespace

void printFrameStatistics(std::ostream& out, const PipelineCounts& c, const FrontEndTimes& times,
                          const OutputTimes& output) {
    const RasterTimes& r = c.raster.times;
    out << "stages (ms): vertex " << milliseconds(times.vertexMs) << ", clip " << milliseconds(times.clipMs)
        << ", setup " << milliseconds(r.setupMs) << ", bin " << milliseconds(r.binMs) << ", raster "
        << milliseconds(r.rasterMs) << " (of which shade " << milliseconds(r.shadeMs) << ", summed over threads)"
        << ", resolve " << milliseconds(output.resolveMs) << ", encode " << milliseconds(output.encodeMs) << ", write "
        << milliseconds(output.writeMs) << "\n";
    out << "triangles: " << c.trianglesSubmitted << " in, " << c.trianglesTriviallyAccepted << " trivially accepted, "
        << c.trianglesTriviallyRejected << " trivially rejected, " << c.trianglesClipped << " clipped ("
        << c.trianglesClippedAway << " clipped away); " << c.fanPieces << " fan pieces: " << c.piecesBackFacing
        << " back-facing, " << c.piecesDegenerate << " degenerate after snapping, " << c.screenTrianglesDrawn
        << " drawn\n";
    out << "fragments: " << c.raster.fragmentsShaded << " shaded (" << c.raster.fragmentsDiscarded << " discarded), "
        << c.raster.fragmentsDepthRejected << " depth-rejected, " << c.raster.fragmentsHidden
        << " hidden before shading; samples: " << c.raster.samplesCovered << " covered, "
        << c.raster.samplesPassedDepth << " written\n";
}

}  // namespace rasterpipe::cli
