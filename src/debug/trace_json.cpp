// JSON output of the pipeline tracer (trace_format.hpp). Key names follow the stages.
#include <rasterpipe/debug/trace_format.hpp>

#include <bit>

#include "json_values.hpp"

namespace rasterpipe::debug {

using json = nlohmann::ordered_json;

json jsonPlaneNames(std::uint8_t bits) {
    json names = json::array();
    for (int plane = 0; plane < kFrustumPlaneCount; ++plane)
        if (bits & (1u << plane)) names.push_back(frustumPlaneName(plane));
    return names;
}

const char* facingName(Facing facing) {
    switch (facing) {
        case Facing::Front: return "front";
        case Facing::Back: return "back";
        case Facing::Degenerate: return "degenerate";
    }
    return "?";
}

namespace {

json jsonSampleMask(std::uint32_t mask, int samples) {
    json bits = json::array();
    for (int s = 0; s < samples; ++s)
        if (mask & (1u << s)) bits.push_back(s);
    return bits;
}

json jsonFrame(const TraceFrame& frame) {
    return {{"scene", frame.scene},
            {"width", frame.width},
            {"height", frame.height},
            {"samples_per_pixel", frame.samplesPerPixel},
            {"background_linear", jsonVec(frame.background)},
            {"world_to_eye", jsonMatrix(frame.worldToEye)},
            {"eye_to_clip", jsonMatrix(frame.eyeToClip)}};
}

json jsonScreenVertex(const ScreenVertex& v) {
    return {{"position", jsonVec(v.position)},
            {"depth", jsonNumber(v.depth)},
            {"inverse_w", jsonNumber(v.inverseW)},
            {"varyings", jsonVaryings(v.varyings)}};
}

json jsonPiece(const TracedPiece& piece, bool withCounts) {
    json vertices = json::array();
    for (const ScreenVertex& v : piece.triangle.vertices) vertices.push_back(jsonVec(v.position));
    const TriangleSetup& s = piece.setup;
    json edges = json::array();
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& e = s.edges[static_cast<std::size_t>(i)];
        edges.push_back({{"opposite_vertex", s.originalIndex[static_cast<std::size_t>(i)]},
                         {"step_x", e.stepX},
                         {"step_y", e.stepY},
                         {"origin", jsonFixedPoint(e.origin)},
                         {"top_left", e.topLeft},
                         {"bias", e.bias}});
    }
    json snapped = json::array();
    for (const FixedPoint2& p : s.snapped) snapped.push_back(jsonFixedPoint(p));
    json j = {{"piece", piece.pieceIndex},
              {"polygon_vertices", piece.polygonVertices},
              {"screen_vertices", vertices},
              {"facing", facingName(piece.facing)},
              {"culled", piece.culled},
              {"setup",
               {{"vertex_order", s.originalIndex},
                {"snapped_subpixels", snapped},
                {"double_area", s.doubleArea},
                {"edges", edges},
                {"bounding_box", {s.minX, s.minY, s.maxX, s.maxY}}}}};
    if (withCounts) {
        j["pixels_covered"] = piece.pixelsCovered;
        j["pixels_passed_depth"] = piece.pixelsPassedDepth;
        j["pixels_written"] = piece.pixelsWritten;
        j["samples_covered"] = piece.samplesCovered;
        j["samples_written"] = piece.samplesPassedDepth;
        j["fragments_discarded"] = piece.fragmentsDiscarded;
    }
    return j;
}

json jsonJourney(const TriangleJourney& journey, bool withCounts) {
    json vertices = json::array();
    for (const TracedVertex& v : journey.vertices) {
        json distances = json::object();
        for (int plane = 0; plane < kFrustumPlaneCount; ++plane)
            distances[frustumPlaneName(plane)] = jsonNumber(v.planeDistances[static_cast<std::size_t>(plane)]);
        vertices.push_back({{"mesh_vertex", v.meshIndex},
                            {"object", {{"position", jsonVec(v.object.position)},
                                        {"normal", jsonVec(v.object.normal)},
                                        {"color", jsonVec(v.object.color)},
                                        {"texcoord", jsonVec(v.object.texcoord)}}},
                            {"world", {{"position", jsonVec(v.world.position)}, {"normal", jsonVec(v.world.normal)}}},
                            {"eye", {{"position", jsonVec(v.eye.position)}, {"normal", jsonVec(v.eye.varyings.normal())}}},
                            {"clip", {{"position", jsonVec(v.clip.position)},
                                      {"outcode", v.outcode},
                                      {"outside", jsonPlaneNames(v.outcode)},
                                      {"plane_distances", distances}}}});
    }
    const ClippedPolygon& c = journey.clipped;
    json clippedVertices = json::array();
    for (int i = 0; i < c.count; ++i) {
        const ClippedVertex& v = c.vertices[static_cast<std::size_t>(i)];
        clippedVertices.push_back({{"position", jsonVec(v.vertex.position)},
                                   {"weights", jsonVec(v.weights)},
                                   {"created_by_plane", v.createdByPlane < 0 ? json(nullptr) : json(frustumPlaneName(v.createdByPlane))}});
    }
    json j = {{"instance", journey.instanceIndex},
              {"instance_name", journey.instanceName},
              {"triangle", journey.triangleIndex},
              {"model_to_world", jsonMatrix(journey.modelToWorld)},
              {"mirrored", journey.mirrored},
              {"double_sided", journey.doubleSided},
              {"shader", journey.shader},
              {"vertices", vertices},
              {"clipped", {{"trivially_accepted", c.triviallyAccepted},
                           {"trivially_rejected", c.triviallyRejected},
                           {"planes_cut", jsonPlaneNames(c.planesCut)},
                           {"vertices", clippedVertices}}}};
    if (journey.projected) {
        json ndc = json::array(), screen = json::array();
        for (int i = 0; i < journey.ndc.count; ++i) {
            const NdcVertex& v = journey.ndc.vertices[static_cast<std::size_t>(i)];
            ndc.push_back({{"ndc", jsonVec(v.ndc)}, {"inverse_w", jsonNumber(v.inverseW)}});
        }
        for (int i = 0; i < journey.screen.count; ++i) screen.push_back(jsonScreenVertex(journey.screen.vertices[static_cast<std::size_t>(i)]));
        j["ndc"] = ndc;
        j["screen"] = screen;
        j["face_normal_eye"] = jsonVec(journey.faceNormal);
        json pieces = json::array();
        for (const TracedPiece& piece : journey.pieces) pieces.push_back(jsonPiece(piece, withCounts));
        j["pieces"] = pieces;
    }
    return j;
}

json jsonSamples(const std::vector<Vec4f>& colors, const std::vector<float>& depths) {
    json samples = json::array();
    for (std::size_t s = 0; s < colors.size(); ++s) {
        samples.push_back({{"color", jsonVec(colors[s])}, {"depth", jsonNumber(depths[s])}});
    }
    return samples;
}

json jsonFragment(const TracedFragment& f, int samplesPerPixel) {
    json samples = json::array();
    for (const TracedSample& s : f.samples) {
        samples.push_back({{"sample", s.index},
                           {"offset_sixteenths", {s.offset.x, s.offset.y}},
                           {"position_subpixels", jsonFixedPoint(s.position)},
                           {"edge_values", s.edgeValues},
                           {"covered", s.covered},
                           {"barycentric", jsonVec(s.lambda)},
                           {"depth", jsonNumber(s.depth)},
                           {"stored_depth", jsonNumber(s.storedDepth)},
                           {"passed_depth", s.passedDepth}});
    }
    json j = {{"journey", f.journey},
              {"piece", f.piece},
              {"verdict", f.verdict},
              {"centre_subpixels", jsonFixedPoint(f.centre)},
              {"centre_edge_values", f.centreEdgeValues},
              {"centre_barycentric_setup_order", jsonVec(f.centreLambda)},
              {"centre_barycentric_screen", jsonVec(f.centreLambdaScreen)},
              {"centre_barycentric_original", jsonVec(f.centreLambdaOriginal)},
              {"coverage", jsonSampleMask(f.coverage, samplesPerPixel)},
              {"passed_depth", jsonSampleMask(f.passedDepth, samplesPerPixel)},
              {"samples", samples}};
    if (f.verdict.rfind("culled", 0) == 0) return j;
    j["depth_test"] = f.depthTest;
    j["depth_write"] = f.depthWrite;
    j["blended"] = f.blended;
    j["shaded"] = f.shaded;
    if (f.shaded) {
        const FragmentInput& in = f.input;
        j["shader_input"] = {{"pixel", {in.x, in.y}},
                             {"varyings", jsonVaryings(in.varyings)},
                             {"texcoord_dx", jsonVec(in.texcoordDx)},
                             {"texcoord_dy", jsonVec(in.texcoordDy)},
                             {"texture_lod", textureLodRuleName(in.textureLod)},
                             {"front_facing", in.frontFacing},
                             {"face_normal", jsonVec(in.faceNormal)}};
        j["shader_output"] = {{"color", jsonVec(f.output.color)}, {"discard", f.output.discard}};
    }
    j["before"] = jsonSamples(f.colorBefore, f.depthBefore);
    j["after"] = jsonSamples(f.colorAfter, f.depthAfter);
    j["matches_render"] = f.matchesRender;
    return j;
}

}  // namespace

std::string formatPixelTraceJson(const PixelTrace& trace) {
    json journeys = json::array();
    for (const TriangleJourney& journey : trace.journeys) journeys.push_back(jsonJourney(journey, false));
    json fragments = json::array();
    for (const TracedFragment& f : trace.fragments) fragments.push_back(jsonFragment(f, trace.frame.samplesPerPixel));
    json others = json::array();
    for (const TracedPrimitiveWrite& w : trace.otherWrites) {
        others.push_back({{"instance", w.instanceIndex},
                          {"instance_name", w.instanceName},
                          {"kind", w.kind},
                          {"index", w.index},
                          {"before", jsonSamples(w.colorBefore, w.depthBefore)},
                          {"after", jsonSamples(w.colorAfter, w.depthAfter)}});
    }
    json srgb = json::array();
    for (int c = 0; c < (trace.frame.withAlpha ? 4 : 3); ++c) srgb.push_back(trace.finalSrgb8[static_cast<std::size_t>(c)]);
    json final = {{"samples", jsonSamples(trace.finalSamples, trace.finalDepths)},
                  {"resolved_linear", jsonVec(trace.finalLinear)}};
    if (trace.toneMapped) {
        final["tone_mapping"] = trace.toneMapping;
        final["exposure_ev"] = trace.exposureEv;
        final["tone_mapped"] = jsonVec(trace.finalToneMapped);
    }
    final["srgb8"] = srgb;
    json j = {{"trace", "pixel"},
              {"pixel", {trace.x, trace.y}},
              {"frame", jsonFrame(trace.frame)},
              {"journeys", journeys},
              {"fragments", fragments},
              {"lines_and_points", others},
              {"unexplained_changes", trace.unexplainedChanges},
              {"final", final}};
    return j.dump(2) + "\n";
}

std::string formatTriangleTraceJson(const TriangleTrace& trace) {
    json pixels = json::array();
    for (const TracedPixelVisit& p : trace.pixels) {
        pixels.push_back({{"pixel", {p.x, p.y}},
                          {"piece", p.piece},
                          {"coverage", jsonSampleMask(p.coverage, trace.frame.samplesPerPixel)},
                          {"passed_depth", jsonSampleMask(p.passedDepth, trace.frame.samplesPerPixel)},
                          {"shaded", p.shaded},
                          {"discarded", p.discarded},
                          {"written", p.written},
                          {"visible_at_end", p.visibleAtEnd}});
    }
    json j = {{"trace", "triangle"},
              {"frame", jsonFrame(trace.frame)},
              {"fate", trace.fate},
              {"journey", trace.drawn ? jsonJourney(trace.journey, true) : json(nullptr)},
              {"pixels_covered", trace.pixelsCovered},
              {"pixels_passed_depth", trace.pixelsPassedDepth},
              {"pixels_written", trace.pixelsWritten},
              {"pixels_visible_at_end", trace.pixelsVisibleAtEnd},
              {"samples_covered", trace.samplesCovered},
              {"samples_written", trace.samplesPassedDepth},
              {"fragments_discarded", trace.fragmentsDiscarded},
              {"matches_render", trace.matchesRender},
              {"pixels", pixels}};
    return j.dump(2) + "\n";
}

}  // namespace rasterpipe::debug
