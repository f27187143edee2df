#include <rasterpipe/debug/stage_pictures.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include <rasterpipe/debug/bitmap_font.hpp>
#include <rasterpipe/image/srgb.hpp>
#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/raster/raster_backend.hpp>

namespace rasterpipe::debug {

namespace {

using Rgb8 = std::array<std::uint8_t, 3>;

// The colours of the pictures (linear light for geometry, sRGB for the legend).
const Vec4f kFrustumColor{1.0f, 0.8f, 0.1f, 1};
const Vec4f kAxisX{0.9f, 0.1f, 0.08f, 1};
const Vec4f kAxisY{0.1f, 0.8f, 0.1f, 1};
const Vec4f kAxisZ{0.15f, 0.3f, 1.0f, 1};
const Vec4f kCubeColor{0.85f, 0.85f, 0.85f, 1};
const Vec4f kClippedAwayColor{0.75f, 0.05f, 0.12f, 1};
const Vec4f kOutlineColor{0.95f, 0.95f, 0.95f, 1};
const Vec4f kCulledOutlineColor{1.0f, 0.12f, 0.1f, 1};
const Vec4f kPictureBackground{0.012f, 0.014f, 0.02f, 1};
constexpr Rgb8 kLegendTitle{255, 255, 255};
constexpr Rgb8 kLegendText{200, 205, 215};

// How far the pictures show a view frustum whose far plane is far away: this factor times
// the depth of the farthest instance centre (so the frustum ends just past the scene).
constexpr double kFrustumDisplayMargin = 1.25;
// The NDC picture shows clipped-away geometry up to this multiple of the cube.
constexpr double kNdcDisplayExtent = 3.0;

struct Segment {
    Vec3d a, b;
    Vec4f color;
};

MeshInstance lineInstance(const std::string& name, const std::vector<Segment>& segments) {
    auto mesh = std::make_shared<ObjectSpaceMesh>();
    mesh->name = name;
    mesh->topology = Topology::Lines;
    for (const Segment& s : segments) {
        for (const Vec3d& p : {s.a, s.b}) {
            ObjectSpaceVertex v;
            v.position = p;
            v.color = s.color;
            mesh->indices.push_back(static_cast<std::uint32_t>(mesh->vertices.size()));
            mesh->vertices.push_back(v);
        }
    }
    MeshInstance instance;
    instance.name = name;
    instance.mesh = mesh;
    instance.material.shading = ShadingModel::Unlit;
    return instance;
}

struct FlatTriangle {
    std::array<Vec3d, 3> positions;
    std::array<Vec4f, 3> colors;
};

MeshInstance flatInstance(const std::string& name, const std::vector<FlatTriangle>& triangles) {
    auto mesh = std::make_shared<ObjectSpaceMesh>();
    mesh->name = name;
    for (const FlatTriangle& t : triangles) {
        for (int k = 0; k < 3; ++k) {
            ObjectSpaceVertex v;
            v.position = t.positions[static_cast<std::size_t>(k)];
            v.color = t.colors[static_cast<std::size_t>(k)];
            mesh->indices.push_back(static_cast<std::uint32_t>(mesh->vertices.size()));
            mesh->vertices.push_back(v);
        }
    }
    MeshInstance instance;
    instance.name = name;
    instance.mesh = mesh;
    instance.material.shading = ShadingModel::Unlit;
    instance.material.doubleSided = true;
    return instance;
}

void addAxes(std::vector<Segment>& out, const Mat4d& frame, double length) {
    Vec3d o = transformPoint(frame, Vec3d{0, 0, 0});
    out.push_back({o, transformPoint(frame, Vec3d{length, 0, 0}), kAxisX});
    out.push_back({o, transformPoint(frame, Vec3d{0, length, 0}), kAxisY});
    out.push_back({o, transformPoint(frame, Vec3d{0, 0, length}), kAxisZ});
}

// The eye-space corners of the view frustum at the near plane and at eye depth `depth`
// (perspective or orthographic alike: each corner moves along the line of its NDC (x, y)).
std::array<Vec3d, 8> frustumCorners(const Mat4d& eyeToClip, double depth) {
    Mat4d clipToEye = eyeToClip.inverse();
    std::array<Vec3d, 8> corners;
    const double xs[4] = {-1, 1, 1, -1}, ys[4] = {-1, -1, 1, 1};
    for (int i = 0; i < 4; ++i) {
        Vec4d nearPoint = clipToEye * Vec4d{xs[i], ys[i], -1, 1};
        Vec4d midPoint = clipToEye * Vec4d{xs[i], ys[i], 0, 1};
        Vec3d a = nearPoint.xyz() / nearPoint.w, b = midPoint.xyz() / midPoint.w;
        double t = (b.z - a.z) != 0 ? (-depth - a.z) / (b.z - a.z) : 0;
        corners[static_cast<std::size_t>(i)] = a;
        corners[static_cast<std::size_t>(i + 4)] = a + (b - a) * t;
    }
    return corners;
}

void addFrustum(std::vector<Segment>& out, const std::array<Vec3d, 8>& eyeCorners, const Mat4d& eyeToWorld) {
    std::array<Vec3d, 8> c;
    for (std::size_t i = 0; i < 8; ++i) c[i] = transformPoint(eyeToWorld, eyeCorners[i]);
    Vec3d eye = transformPoint(eyeToWorld, Vec3d{0, 0, 0});
    for (int i = 0; i < 4; ++i) {
        std::size_t j = static_cast<std::size_t>((i + 1) % 4), k = static_cast<std::size_t>(i);
        out.push_back({c[k], c[j], kFrustumColor});              // near rectangle
        out.push_back({c[k + 4], c[j + 4], kFrustumColor});      // far rectangle
        out.push_back({c[k], c[k + 4], kFrustumColor});          // side edges
        Vec4f dim{kFrustumColor.x * 0.45f, kFrustumColor.y * 0.45f, kFrustumColor.z * 0.45f, 1};
        out.push_back({eye, c[k], dim});                         // to the eye
    }
}

double displayDepth(const Scene& scene, const Mat4d& worldToEye) {
    double deepest = 0;
    for (const MeshInstance& instance : scene.instances) {
        if (!instance.mesh || instance.mesh->vertices.empty()) continue;
        Vec3d lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
        Vec3d hi = -lo;
        for (const ObjectSpaceVertex& v : instance.mesh->vertices) {
            for (int a = 0; a < 3; ++a) {
                lo[static_cast<std::size_t>(a)] = std::min(lo[static_cast<std::size_t>(a)], v.position[static_cast<std::size_t>(a)]);
                hi[static_cast<std::size_t>(a)] = std::max(hi[static_cast<std::size_t>(a)], v.position[static_cast<std::size_t>(a)]);
            }
        }
        double depth = -transformPoint(worldToEye * instance.modelToWorld, (lo + hi) * 0.5).z;
        deepest = std::max(deepest, depth);
    }
    double nearDepth = scene.camera.znear > 0 ? scene.camera.znear : 0.1;
    double d = std::max(deepest * kFrustumDisplayMargin, nearDepth * 4);
    return std::min(d, scene.camera.zfar);
}

Scene pictureScene(const Scene& scene) {
    Scene s;
    s.width = scene.width;
    s.height = scene.height;
    s.samples = scene.samples;
    s.background = kPictureBackground;
    return s;
}

// A perspective overview camera at `centre + direction · distance` looking at `centre`.
Camera overviewCamera(Vec3d centre, Vec3d direction, double distance, Vec3d up) {
    Camera c;
    Vec3d position = centre + normalize(direction) * distance;
    if (length(cross(normalize(direction), normalize(up))) < 1e-6) up = Vec3d{0, 0, -1};
    c.cameraToWorld = lookAtCameraToWorld(position, centre, up);
    c.yfov = radians(45.0);
    c.znear = distance * 0.02;
    c.zfar = distance * 20;
    return c;
}

Srgb8Image renderPicture(const Scene& scene) {
    RenderResult result = renderScene(scene);
    return encodeToSrgb8(result.framebuffer.resolve(), false);
}

void drawLegend(Srgb8Image& image, const std::vector<std::string>& lines) {
    int y = 4;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        drawText(image, 4, y, lines[i], i == 0 ? kLegendTitle : kLegendText);
        y += kLineAdvance;
    }
}

std::string formatted(const char* format, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, value);
    return buffer;
}

// Sutherland–Hodgman against one plane d(P) = n · P ≥ 0 of homogeneous space, for the NDC
// picture's own decomposition (the real clipper is clip_to_frustum.cpp; this one only
// decides what to draw in which colour).
std::vector<Vec4d> clipPolygonByPlane(const std::vector<Vec4d>& polygon, const Vec4d& n) {
    std::vector<Vec4d> out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec4d& a = polygon[i];
        const Vec4d& b = polygon[(i + 1) % polygon.size()];
        double da = dot(n, a), db = dot(n, b);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

const Vec4d kFrustumPlaneVectors[kFrustumPlaneCount] = {{1, 0, 0, 1}, {-1, 0, 0, 1}, {0, 1, 0, 1},
                                                        {0, -1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1}};

// Mirrored z: the near face of the cube (NDC z = −1) ends up in front of the overview camera.
Vec3d ndcPicturePoint(const Vec3d& ndc) { return {ndc.x, ndc.y, -ndc.z}; }

void addFan(std::vector<FlatTriangle>& out, const std::vector<Vec3d>& points, const std::vector<Vec4f>& colors) {
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        out.push_back({{points[0], points[i], points[i + 1]}, {colors[0], colors[i], colors[i + 1]}});
    }
}

// The parts of a clip-space triangle outside the frustum: plane by plane, the part of what
// is left that lies outside that plane; then only what is in front of the eye and within
// kNdcDisplayExtent of the cube, divided by w.
void addClippedAwayParts(std::vector<FlatTriangle>& out, const ClipSpaceTriangle& triangle) {
    std::vector<Vec4d> remaining = {triangle.vertices[0].position, triangle.vertices[1].position, triangle.vertices[2].position};
    for (int plane = 0; plane < kFrustumPlaneCount && remaining.size() >= 3; ++plane) {
        const Vec4d& n = kFrustumPlaneVectors[plane];
        std::vector<Vec4d> outside = clipPolygonByPlane(remaining, n * -1.0);
        remaining = clipPolygonByPlane(remaining, n);
        for (int box = 0; box < kFrustumPlaneCount && outside.size() >= 3; ++box) {
            Vec4d b = kFrustumPlaneVectors[box];
            b.w = kNdcDisplayExtent;
            outside = clipPolygonByPlane(outside, b);
        }
        outside = clipPolygonByPlane(outside, Vec4d{0, 0, 0, 1e-9});
        if (outside.size() < 3) continue;
        std::vector<Vec3d> points;
        for (const Vec4d& p : outside) points.push_back(ndcPicturePoint(p.xyz() / p.w));
        addFan(out, points, std::vector<Vec4f>(points.size(), kClippedAwayColor));
    }
}

class OutlineShader final : public FragmentShader {
public:
    VaryingMask varyingsRead() const override { return kColorVaryings; }
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override {
        for (int c = 0; c < 4; ++c)
            for (int lane = 0; lane < batch.laneCount(); ++lane) out.color[c][lane] = batch.varyings[kVaryingColorR + c][lane];
    }
};

std::vector<Light> worldLights(const Scene& scene) { return scene.lights.empty() ? defaultLights(scene.camera) : scene.lights; }

StagePicture worldPicture(const Scene& scene, double depth) {
    const Mat4d worldToEye = scene.camera.worldToEye();
    const Mat4d eyeToWorld = scene.camera.cameraToWorld;
    const Mat4d eyeToClip = scene.camera.projection(static_cast<double>(scene.width) / scene.height);
    std::array<Vec3d, 8> corners = frustumCorners(eyeToClip, depth);
    Vec3d lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec3d hi = -lo;
    std::vector<Vec3d> region(corners.begin(), corners.end());
    region.push_back(Vec3d{0, 0, 0});
    for (Vec3d& p : region) {
        p = transformPoint(eyeToWorld, p);
        for (std::size_t a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
        }
    }
    Vec3d centre = (lo + hi) * 0.5;
    double radius = length(hi - lo) * 0.5;

    Scene s = pictureScene(scene);
    s.instances = scene.instances;
    s.lights = worldLights(scene);
    std::vector<Segment> segments;
    addFrustum(segments, corners, eyeToWorld);
    addAxes(segments, eyeToWorld, radius * 0.12);
    addAxes(segments, Mat4d::identity(), radius * 0.3);
    s.instances.push_back(lineInstance("frustum and axes", segments));
    Vec3d right = eyeToWorld.column(0).xyz(), back = eyeToWorld.column(2).xyz();
    Vec3d direction = normalize(right * 1.0 + back * 0.8) + Vec3d{0, 0.9, 0};
    s.camera = overviewCamera(centre, direction, radius * 2.3, Vec3d{0, 1, 0});
    StagePicture picture{"1-world.png", renderPicture(s)};
    Vec3d eye = eyeToWorld.translation();
    drawLegend(picture.image, {"WORLD SPACE - overview camera",
                               "yellow: view frustum (cut at depth " + formatted("%.3g", depth) + ")",
                               "eye at (" + formatted("%.3g", eye.x) + ", " + formatted("%.3g", eye.y) + ", " +
                                   formatted("%.3g", eye.z) + "): small axes",
                               "axes x red, y green, z blue; big: world origin"});
    (void)worldToEye;
    return picture;
}

StagePicture eyePicture(const Scene& scene, double depth) {
    const Mat4d worldToEye = scene.camera.worldToEye();
    const Mat4d eyeToClip = scene.camera.projection(static_cast<double>(scene.width) / scene.height);
    std::array<Vec3d, 8> corners = frustumCorners(eyeToClip, depth);
    Vec3d lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec3d hi = -lo;
    for (const Vec3d& p : corners) {
        for (std::size_t a = 0; a < 3; ++a) {
            lo[a] = std::min({lo[a], p[a], 0.0});
            hi[a] = std::max({hi[a], p[a], 0.0});
        }
    }
    Vec3d centre = (lo + hi) * 0.5;
    double radius = length(hi - lo) * 0.5;

    Scene s = pictureScene(scene);
    for (const MeshInstance& instance : scene.instances) {
        MeshInstance moved = instance;
        moved.modelToWorld = worldToEye * instance.modelToWorld;
        s.instances.push_back(moved);
    }
    for (Light light : worldLights(scene)) {
        light.direction = transformDirection(worldToEye, light.direction);
        light.position = transformPoint(worldToEye, light.position);
        s.lights.push_back(light);
    }
    std::vector<Segment> segments;
    addFrustum(segments, corners, Mat4d::identity());
    addAxes(segments, Mat4d::identity(), radius * 0.3);
    s.instances.push_back(lineInstance("frustum and eye axes", segments));
    // From the side (+x) and a little above: −z, the viewing direction, runs to the right.
    s.camera = overviewCamera(centre, Vec3d{1.0, 0.45, 0.35}, radius * 2.3, Vec3d{0, 1, 0});
    StagePicture picture{"2-eye.png", renderPicture(s)};
    drawLegend(picture.image, {"EYE SPACE - eye at the origin, looking down -z",
                               "yellow: view frustum, near " + formatted("%.3g", scene.camera.znear) + ", shown to " +
                                   formatted("%.3g", depth),
                               "eye axes: x red, y green, z blue (backwards)"});
    return picture;
}

StagePicture ndcPicture(const Scene& scene, const StageRecording& recording) {
    Scene s = pictureScene(scene);
    std::vector<FlatTriangle> kept, away;
    for (const RecordedInstance& instance : recording.instances) {
        const Vec4f base = instance.material.baseColorFactor;
        for (const RecordedTriangle& t : instance.triangles) {
            if (t.projected) {
                std::vector<Vec3d> points;
                std::vector<Vec4f> colors;
                for (int i = 0; i < t.ndc.count; ++i) {
                    const NdcVertex& v = t.ndc.vertices[static_cast<std::size_t>(i)];
                    points.push_back(ndcPicturePoint(v.ndc));
                    Vec4f c = v.varyings.color();
                    colors.push_back({c.x * base.x, c.y * base.y, c.z * base.z, 1});
                }
                addFan(kept, points, colors);
            }
            if (!t.clipped.triviallyAccepted) addClippedAwayParts(away, t.clip);
        }
    }
    s.instances.push_back(flatInstance("kept by clipping", kept));
    s.instances.push_back(flatInstance("clipped away", away));
    std::vector<Segment> cube;
    for (int axis = 0; axis < 3; ++axis) {
        for (int i = 0; i < 4; ++i) {
            Vec3d a, b;
            int u = (axis + 1) % 3, v = (axis + 2) % 3;
            a[static_cast<std::size_t>(axis)] = -1;
            b[static_cast<std::size_t>(axis)] = 1;
            a[static_cast<std::size_t>(u)] = b[static_cast<std::size_t>(u)] = (i & 1) ? 1 : -1;
            a[static_cast<std::size_t>(v)] = b[static_cast<std::size_t>(v)] = (i & 2) ? 1 : -1;
            cube.push_back({a, b, kCubeColor});
        }
    }
    s.instances.push_back(lineInstance("NDC cube", cube));
    s.camera = overviewCamera(Vec3d{0, 0, 0}, Vec3d{1.0, 0.75, 1.6}, 5.2, Vec3d{0, 1, 0});
    StagePicture picture{"3-ndc.png", renderPicture(s)};
    drawLegend(picture.image, {"CLIP SPACE / NDC CUBE -1..1, after the divide",
                               "white: the cube, near face (z = -1) in front",
                               "object colours: what clipping kept",
                               "red: cut away by clipping (in front of the eye)"});
    return picture;
}

StagePicture screenPicture(const Scene& scene, const StageRecording& recording, const Framebuffer& finalImage,
                           ToneMapper toneMapper, double exposureEv) {
    Framebuffer target = finalImage;
    // The final image as render would write it (--exposure, --tone-mapping), sample by sample,
    // before the outlines go on top in their own colours.
    for (int y = 0; y < target.height(); ++y) {
        toneMapColors(target.colorSamples(0, y), static_cast<std::size_t>(target.width()) * target.samplesPerPixel(),
                      toneMapper, exposureEv);
    }
    std::vector<ScreenLine> drawn, culled;
    for (const RecordedInstance& instance : recording.instances) {
        for (const RecordedTriangle& t : instance.triangles) {
            for (const RecordedPiece& p : t.pieces) {
                for (int e = 0; e < 3; ++e) {
                    ScreenLine line{{p.triangle.vertices[static_cast<std::size_t>(e)], p.triangle.vertices[static_cast<std::size_t>((e + 1) % 3)]}};
                    for (ScreenVertex& v : line.vertices) v.varyings.setColor(p.culled ? kCulledOutlineColor : kOutlineColor);
                    (p.culled ? culled : drawn).push_back(line);
                }
            }
        }
    }
    OutlineShader shader;
    DrawState state;
    state.shader = &shader;
    state.depthTest = false;
    state.depthWrite = false;
    std::unique_ptr<RasterBackend> backend = makeReferenceBackend();
    backend->drawLines(culled, state, target);
    backend->drawLines(drawn, state, target);
    StagePicture picture{"4-screen.png", encodeToSrgb8(target.resolve(), false)};
    drawLegend(picture.image, {"SCREEN SPACE " + std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                                   " px, row 0 at the top",
                               "white: rasterized triangles (fan pieces)", "red: culled (back-facing or degenerate)"});
    return picture;
}

}  // namespace

std::vector<StagePicture> makeStagePictures(const Scene& scene, const StageRecording& recording, const Framebuffer& finalImage,
                                            ToneMapper toneMapper, double exposureEv) {
    const double depth = displayDepth(scene, scene.camera.worldToEye());
    std::vector<StagePicture> pictures;
    pictures.push_back(worldPicture(scene, depth));
    pictures.push_back(eyePicture(scene, depth));
    pictures.push_back(ndcPicture(scene, recording));
    pictures.push_back(screenPicture(scene, recording, finalImage, toneMapper, exposureEv));
    return pictures;
}

}  // namespace rasterpipe::debug
