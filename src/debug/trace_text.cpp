// The readable report of the pipeline tracer (trace_format.hpp): one section per stage, in
// pipeline order, with the numbers a user checks by hand.
#include <rasterpipe/debug/trace_format.hpp>

#include <bit>
#include <cstdio>
#include <sstream>
#include <string>

namespace rasterpipe::debug {

namespace {

std::string number(double value, int digits = 6) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value + 0.0);
    return buffer;
}

// Built with append, not operator+ chains: GCC 12 at -O3 warns falsely (-Wrestrict) on those.
std::string joined(std::initializer_list<double> values) {
    std::string s = "(";
    bool first = true;
    for (double v : values) {
        if (!first) s.append(", ");
        first = false;
        s.append(number(v));
    }
    s.append(")");
    return s;
}

template <typename T>
std::string vec(Vec2<T> v) { return joined({double(v.x), double(v.y)}); }
template <typename T>
std::string vec(Vec3<T> v) { return joined({double(v.x), double(v.y), double(v.z)}); }
template <typename T>
std::string vec(Vec4<T> v) { return joined({double(v.x), double(v.y), double(v.z), double(v.w)}); }

std::string planeList(std::uint8_t bits) {
    std::string s;
    for (int plane = 0; plane < kFrustumPlaneCount; ++plane) {
        if (!(bits & (1u << plane))) continue;
        if (!s.empty()) s += ", ";
        s += frustumPlaneName(plane);
    }
    return s.empty() ? "none" : s;
}

std::string outcodeBits(std::uint8_t bits) {
    std::string s;
    for (int plane = kFrustumPlaneCount - 1; plane >= 0; --plane) s += (bits & (1u << plane)) ? '1' : '0';
    return s;
}

std::string sampleList(std::uint32_t mask, int samples) {
    std::string s;
    for (int i = 0; i < samples; ++i) {
        if (!(mask & (1u << i))) continue;
        if (!s.empty()) s += " ";
        s += std::to_string(i);
    }
    return s.empty() ? "none" : s;
}

void writeMatrix(std::ostringstream& out, const char* name, const Mat4d& m) {
    out << "  " << name << " (rows):\n";
    for (int r = 0; r < 4; ++r) out << "    [" << number(m.m[r][0]) << "  " << number(m.m[r][1]) << "  " << number(m.m[r][2]) << "  " << number(m.m[r][3]) << "]\n";
}

void writeFrame(std::ostringstream& out, const TraceFrame& frame) {
    out << "scene " << frame.scene << ": " << frame.width << "x" << frame.height << ", " << frame.samplesPerPixel
        << (frame.samplesPerPixel == 1 ? " sample" : " samples") << " per pixel, background (linear) "
        << vec(frame.background) << "\n";
    writeMatrix(out, "world → eye", frame.worldToEye);
    writeMatrix(out, "eye → clip", frame.eyeToClip);
}

void writeJourney(std::ostringstream& out, const TriangleJourney& j, bool withCounts) {
    out << "triangle " << j.triangleIndex << " of instance " << j.instanceIndex << " '" << j.instanceName << "'"
        << " (shader " << j.shader << (j.doubleSided ? ", double-sided" : "") << (j.mirrored ? ", mirrored model TM" : "")
        << ")\n";
    writeMatrix(out, "object → world", j.modelToWorld);
    out << "  1 object space:\n";
    for (int k = 0; k < 3; ++k) {
        const TracedVertex& v = j.vertices[static_cast<std::size_t>(k)];
        out << "    v" << k << " (mesh vertex " << v.meshIndex << ")  position " << vec(v.object.position) << "  normal "
            << vec(v.object.normal) << "  colour " << vec(v.object.color) << "  uv " << vec(v.object.texcoord) << "\n";
    }
    out << "  2 world space:\n";
    for (int k = 0; k < 3; ++k) out << "    v" << k << "  " << vec(j.vertices[static_cast<std::size_t>(k)].world.position) << "\n";
    out << "  3 eye space (camera at the origin, looking down -z):\n";
    for (int k = 0; k < 3; ++k) out << "    v" << k << "  " << vec(j.vertices[static_cast<std::size_t>(k)].eye.position) << "\n";
    out << "  4 clip space (x, y, z, w); outcode bits far near top bottom right left:\n";
    for (int k = 0; k < 3; ++k) {
        const TracedVertex& v = j.vertices[static_cast<std::size_t>(k)];
        out << "    v" << k << "  " << vec(v.clip.position) << "  outcode " << outcodeBits(v.outcode) << " (outside: "
            << planeList(v.outcode) << ")\n";
    }
    const ClippedPolygon& c = j.clipped;
    out << "  5 frustum clipping: ";
    if (c.triviallyRejected) out << "trivially rejected (all vertices outside one plane)\n";
    else if (c.triviallyAccepted) out << "trivially accepted (all vertices inside)\n";
    else out << "planes that cut it: " << planeList(c.planesCut) << "; " << c.count << " vertices left\n";
    for (int i = 0; i < c.count; ++i) {
        const ClippedVertex& v = c.vertices[static_cast<std::size_t>(i)];
        out << "    p" << i << "  " << vec(v.vertex.position) << "  = " << number(v.weights.x) << "·v0 + " << number(v.weights.y)
            << "·v1 + " << number(v.weights.z) << "·v2";
        if (v.createdByPlane >= 0) out << "  (new, on the " << frustumPlaneName(v.createdByPlane) << " plane)";
        out << "\n";
    }
    if (!j.projected) return;
    out << "  6 NDC (after the divide by w):\n";
    for (int i = 0; i < j.ndc.count; ++i) {
        const NdcVertex& v = j.ndc.vertices[static_cast<std::size_t>(i)];
        out << "    p" << i << "  " << vec(v.ndc) << "  1/w " << number(v.inverseW) << "\n";
    }
    out << "  7 screen (pixels, row 0 at the top; depth in [0, 1]):\n";
    for (int i = 0; i < j.screen.count; ++i) {
        const ScreenVertex& v = j.screen.vertices[static_cast<std::size_t>(i)];
        out << "    p" << i << "  " << vec(v.position) << "  depth " << number(v.depth, 9) << "\n";
    }
    out << "  8 triangulation and culling (face normal in eye space " << vec(j.faceNormal) << "):\n";
    for (const TracedPiece& piece : j.pieces) {
        out << "    piece " << piece.pieceIndex << " = (p" << piece.polygonVertices[0] << ", p" << piece.polygonVertices[1] << ", p"
            << piece.polygonVertices[2] << "): " << facingName(piece.facing) << "-facing, "
            << (piece.culled ? "culled" : "rasterized") << ", snapped double area " << piece.setup.doubleArea << " (1/"
            << kSubpixelScale << " px)²";
        if (withCounts && !piece.culled) {
            out << "; " << piece.pixelsCovered << " pixels covered, " << piece.pixelsPassedDepth << " passed the depth test, "
                << piece.pixelsWritten << " written";
        }
        out << "\n";
    }
}

void writeSamplesLine(std::ostringstream& out, const char* label, const std::vector<Vec4f>& colors,
                      const std::vector<float>& depths) {
    out << "      " << label << ":";
    for (std::size_t s = 0; s < colors.size(); ++s) out << "  s" << s << " " << vec(colors[s]) << " z " << number(depths[s], 9);
    out << "\n";
}

}  // namespace

std::string formatPixelTraceText(const PixelTrace& trace) {
    std::ostringstream out;
    out << "rasterpipe trace: pixel (" << trace.x << ", " << trace.y << "), centre (" << trace.x + 0.5 << ", " << trace.y + 0.5
        << ")\n";
    writeFrame(out, trace.frame);
    out << "\n" << trace.fragments.size() << (trace.fragments.size() == 1 ? " triangle reached" : " triangles reached")
        << " this pixel, in draw order.\n";
    const int samples = trace.frame.samplesPerPixel;
    for (std::size_t n = 0; n < trace.fragments.size(); ++n) {
        const TracedFragment& f = trace.fragments[n];
        const TriangleJourney& j = trace.journeys[f.journey];
        const TracedPiece& piece = j.pieces[static_cast<std::size_t>(f.piece)];
        out << "\n== " << n + 1 << ": ";
        writeJourney(out, j, false);
        out << "  9 at the pixel, piece " << piece.pieceIndex << " (setup order v" << piece.setup.originalIndex[0] << " v"
            << piece.setup.originalIndex[1] << " v" << piece.setup.originalIndex[2] << ", clockwise on screen):\n";
        out << "    edge functions at the centre " << "(" << f.centre.x << ", " << f.centre.y << ") subpixels:";
        for (int e = 0; e < 3; ++e) {
            const EdgeFunction& edge = piece.setup.edges[static_cast<std::size_t>(e)];
            out << "  E" << e << " " << f.centreEdgeValues[static_cast<std::size_t>(e)] << (edge.topLeft ? " (top-left)" : "");
        }
        out << "\n    barycentrics at the centre: screen " << vec(f.centreLambdaScreen)
            << ", perspective-correct on the input triangle " << vec(f.centreLambdaOriginal) << "\n";
        out << "    samples (offset in 1/16 px, edge values, covered, depth vs stored):\n";
        for (const TracedSample& s : f.samples) {
            out << "      s" << s.index << " (" << int{s.offset.x} << ", " << int{s.offset.y} << ")  E " << s.edgeValues[0] << " "
                << s.edgeValues[1] << " " << s.edgeValues[2] << "  " << (s.covered ? "covered" : "outside");
            if (s.covered) {
                out << "  depth " << number(s.depth, 9);
                if (f.verdict.rfind("culled", 0) != 0) {
                    out << " < stored " << number(s.storedDepth, 9) << "? " << (s.passedDepth ? "pass" : "FAIL");
                }
            }
            out << "\n";
        }
        out << "    coverage: samples " << sampleList(f.coverage, samples);
        if (f.verdict.rfind("culled", 0) != 0) out << "; depth test passed: " << sampleList(f.passedDepth, samples);
        out << "\n";
        if (f.shaded) {
            const FragmentInput& in = f.input;
            out << "  10 fragment shader (" << j.shader << ") input at the centre: colour " << vec(in.varyings.color()) << ", uv "
                << vec(in.varyings.texcoord()) << ", normal " << vec(in.varyings.normal()) << ", eye position "
                << vec(in.varyings.eyePosition()) << ", " << (in.frontFacing ? "front" : "back") << " face, duv/dx "
                << vec(in.texcoordDx) << ", duv/dy " << vec(in.texcoordDy) << " (texture LOD rule "
                << textureLodRuleName(in.textureLod) << ")\n";
            out << "     output: colour (linear) " << vec(f.output.color) << (f.output.discard ? ", DISCARD" : "") << "\n";
        }
        out << "  => " << f.verdict << "\n";
        if (f.verdict.rfind("culled", 0) != 0) {
            writeSamplesLine(out, "before", f.colorBefore, f.depthBefore);
            writeSamplesLine(out, "after ", f.colorAfter, f.depthAfter);
            if (!f.matchesRender) out << "  !! the framebuffer after the draw differs from this record: please report a tracer bug\n";
        }
    }
    for (const TracedPrimitiveWrite& w : trace.otherWrites) {
        out << "\n== " << w.kind << " " << w.index << " of instance " << w.instanceIndex << " '" << w.instanceName
            << "' changed the pixel\n";
        writeSamplesLine(out, "before", w.colorBefore, w.depthBefore);
        writeSamplesLine(out, "after ", w.colorAfter, w.depthAfter);
    }
    if (trace.unexplainedChanges != 0) {
        out << "\n!! " << trace.unexplainedChanges << " draws changed the pixel without a record: please report a tracer bug\n";
    }
    out << "\nfinal pixel:\n";
    writeSamplesLine(out, "samples", trace.finalSamples, trace.finalDepths);
    out << "  resolved (linear) " << vec(trace.finalLinear);
    if (trace.toneMapped) {
        char ev[32];
        std::snprintf(ev, sizeof ev, "%+g EV", trace.exposureEv);
        out << " → " << trace.toneMapping << ", " << ev << ": " << vec(trace.finalToneMapped);
    }
    out << " → sRGB8 (" << int{trace.finalSrgb8[0]} << ", "
        << int{trace.finalSrgb8[1]} << ", " << int{trace.finalSrgb8[2]};
    if (trace.frame.withAlpha) out << ", " << int{trace.finalSrgb8[3]};
    char hex[16];
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x", trace.finalSrgb8[0], trace.finalSrgb8[1], trace.finalSrgb8[2]);
    out << ") " << hex << "\n";
    return out.str();
}

std::string formatTriangleTraceText(const TriangleTrace& trace, int maxPixelsListed) {
    std::ostringstream out;
    out << "rasterpipe trace: one triangle\n";
    writeFrame(out, trace.frame);
    out << "\n";
    if (trace.drawn) writeJourney(out, trace.journey, true);
    out << "\nfate: " << trace.fate << "\n";
    if (!trace.pixels.empty()) {
        out << "samples: " << trace.samplesCovered << " covered, " << trace.samplesPassedDepth << " written; "
            << trace.fragmentsDiscarded << " fragments discarded by the shader\n";
        out << "pixels (x, y: coverage / passed depth / result):\n";
        int listed = 0;
        for (const TracedPixelVisit& p : trace.pixels) {
            if (listed++ == maxPixelsListed) {
                out << "  … " << trace.pixels.size() - static_cast<std::size_t>(maxPixelsListed) << " more (--json lists all)\n";
                break;
            }
            out << "  " << p.x << ", " << p.y << ": samples " << sampleList(p.coverage, trace.frame.samplesPerPixel) << " / "
                << sampleList(p.passedDepth, trace.frame.samplesPerPixel) << " / "
                << (p.written ? (p.visibleAtEnd ? "written, visible at the end" : "written, overdrawn later")
                              : (p.discarded ? "discarded" : "hidden by the depth test"))
                << "\n";
        }
    }
    if (!trace.matchesRender) out << "!! the framebuffer differs from the trace's prediction: please report a tracer bug\n";
    return out.str();
}

}  // namespace rasterpipe::debug
