#include <rasterpipe/scene/json_scene.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/image/color.hpp>
#include <rasterpipe/io/file_confinement.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/json_nesting.hpp>
#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/spec.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>
#include <rasterpipe/scene/environment_light.hpp>
#include <rasterpipe/scene/json_reader.hpp>
#include <rasterpipe/scene/primitives.hpp>

#include "json_animation.hpp"

namespace rasterpipe {

namespace {

// Sphere segments and rings and plane subdivisions: at most 1024 each, i.e. about two million
// triangles, so that a typo cannot ask for gigabytes (4096² quads would be 33 million).
constexpr int kMaxPrimitiveDivisions = 1024;

// Mirroring through the x–y plane turns a left-handed scene into its right-handed twin.
const Mat4d kMirrorZ = scale(Vec3d{1, 1, -1});

// The rotation whose −z axis points from `position` to the target and whose +y is as close
// to `up` as it can be: the camera convention (look down −z), used for objects too.
Mat3d readLookAt(const JsonReader& node, Vec3d position) {
    node.rejectUnknownKeys({"target", "up"});
    Vec3d target = node.child("target").vec3();
    Vec3d up = node.has("up") ? node.child("up").vec3() : Vec3d{0, 1, 0};
    if (length(target - position) == 0) node.child("target").fail("the target is the position itself");
    if (length(up) == 0 || length(cross(normalize(target - position), normalize(up))) < 1e-9) {
        (node.has("up") ? node.child("up") : node).fail("\"up\" must not be zero or parallel to the viewing direction");
    }
    return lookAtCameraToWorld(position, target, up).upperLeft3x3();
}

// {"REPR": [numbers]} in any representation of orientation/spec.hpp, or
// {"look-at": {"target": [x, y, z], "up": [x, y, z]}} seen from `position`.
Mat3d readOrientation(const JsonReader& node, Vec3d position = {0, 0, 0}) {
    node.requireObject();
    if (node.value().size() != 1) node.fail("expected exactly one representation, e.g. {\"euler-xyz\": [0, 90, 0]}");
    std::string key = node.value().begin().key();
    JsonReader values = node.child(key);
    if (key == "look-at") return readLookAt(values, position);
    try {
        return orientationMatrixFromValues(key, values.numbers());
    } catch (const InputError& error) {
        values.fail(error.problem());
    }
}

Mat4d readTransform(const JsonReader& node) {
    node.rejectUnknownKeys({"translate", "orientation", "scale", "matrix"});
    if (node.has("matrix")) {
        if (node.value().size() != 1) node.fail("\"matrix\" cannot be combined with translate, orientation or scale");
        JsonReader m = node.child("matrix");
        std::vector<double> v = m.numbers();
        if (v.size() != 16) m.fail("expected 16 numbers (row-major 4×4)");
        Mat4d r;
        for (int i = 0; i < 16; ++i) r.m[i / 4][i % 4] = v[i];
        if (!r.isAffine()) m.fail("the last row must be 0, 0, 0, 1");
        if (r.upperLeft3x3().determinant() == 0) m.fail("the matrix is singular");
        return r;
    }
    Mat4d t = Mat4d::identity(), rotation = Mat4d::identity(), s = Mat4d::identity();
    if (node.has("translate")) t = translate(node.child("translate").vec3());
    if (node.has("orientation")) {
        Vec3d position = node.has("translate") ? node.child("translate").vec3() : Vec3d{0, 0, 0};
        rotation = Mat4d::fromMat3(readOrientation(node.child("orientation"), position));
    }
    if (node.has("scale")) {
        JsonReader sc = node.child("scale");
        Vec3d factors = sc.value().is_number() ? Vec3d{sc.number(), sc.number(), sc.number()} : sc.vec3();
        if (factors.x == 0 || factors.y == 0 || factors.z == 0) sc.fail("scale factors must not be zero");
        s = scale(factors);
    }
    return t * rotation * s;  // scale first, then rotate, then translate
}

Camera readCamera(const JsonReader& node, double aspect, bool leftHanded) {
    node.rejectUnknownKeys({"position", "look_at", "up", "orientation", "projection", "fov_y", "near", "far", "ymag",
                            "xmag", "aspect_ratio"});
    Camera camera;
    Vec3d position = node.has("position") ? node.child("position").vec3() : Vec3d{0, 0, 5};
    if (node.has("look_at") && node.has("orientation")) node.fail("give either \"look_at\" or \"orientation\", not both");
    Vec3d mirror = leftHanded ? Vec3d{1, 1, -1} : Vec3d{1, 1, 1};
    auto m = [&](Vec3d v) { return Vec3d{v.x * mirror.x, v.y * mirror.y, v.z * mirror.z}; };
    if (node.has("orientation")) {
        Mat4d c = translate(position) * Mat4d::fromMat3(readOrientation(node.child("orientation"), position));
        camera.cameraToWorld = leftHanded ? kMirrorZ * c * kMirrorZ : c;
    } else {
        Vec3d target = node.has("look_at") ? node.child("look_at").vec3() : Vec3d{0, 0, 0};
        Vec3d up = node.has("up") ? node.child("up").vec3() : Vec3d{0, 1, 0};
        if (length(target - position) == 0) node.child("look_at").fail("the camera cannot look at its own position");
        if (length(cross(normalize(target - position), normalize(up))) < 1e-9) {
            (node.has("up") ? node.child("up") : node).fail("\"up\" must not be parallel to the viewing direction");
        }
        camera.cameraToWorld = lookAtCameraToWorld(m(position), m(target), m(up));
    }
    std::string projection = node.has("projection") ? node.child("projection").string() : "perspective";
    if (projection != "perspective" && projection != "orthographic") {
        node.child("projection").fail("expected \"perspective\" or \"orthographic\", got \"" + projection + "\"");
    }
    camera.kind = projection == "perspective" ? ProjectionKind::Perspective : ProjectionKind::Orthographic;
    if (node.has("fov_y")) camera.yfov = radians(node.child("fov_y").numberInRange(0, 180, false, false));
    else camera.yfov = radians(50.0);
    camera.znear = node.has("near") ? node.child("near").numberInRange(0, 1e300, camera.kind == ProjectionKind::Orthographic, true) : 0.1;
    camera.zfar = 1000;
    if (node.has("far")) {
        JsonReader far = node.child("far");
        if (far.value().is_string() && far.string() == "infinity") {
            if (camera.kind == ProjectionKind::Orthographic) far.fail("an orthographic camera needs a finite far plane");
            camera.zfar = std::numeric_limits<double>::infinity();
        } else {
            camera.zfar = far.number();
            if (!(camera.zfar > camera.znear)) far.fail("far must be greater than near");
        }
    } else if (!(camera.zfar > camera.znear)) {
        node.fail("far (default 1000) must be greater than near");
    }
    if (node.has("aspect_ratio")) camera.aspectRatio = node.child("aspect_ratio").numberInRange(0, 1e6, false, true);
    camera.ymag = node.has("ymag") ? node.child("ymag").numberInRange(0, 1e300, false, true) : 1.0;
    camera.xmag = node.has("xmag") ? node.child("xmag").numberInRange(0, 1e300, false, true)
                                   : camera.ymag * camera.aspectRatio.value_or(aspect);
    return camera;
}

// A light (docs/scene-format.md, "Lights"): KHR_lights_punctual's directional, point and
// spot lights, written with positions and directions instead of a node, angles in degrees.
Light readLight(const JsonReader& node, bool leftHanded) {
    node.rejectUnknownKeys({"type", "direction", "position", "color", "intensity", "range", "inner_cone_angle",
                            "outer_cone_angle"});
    Light light;
    std::string type = node.child("type").string();
    if (type == "directional") light.kind = Light::Kind::Directional;
    else if (type == "point") light.kind = Light::Kind::Point;
    else if (type == "spot") light.kind = Light::Kind::Spot;
    else if (type == "ambient") light.kind = Light::Kind::Ambient;
    else node.child("type").fail("expected \"directional\", \"point\", \"spot\" or \"ambient\", got \"" + type + "\"");
    double zSign = leftHanded ? -1 : 1;
    const bool positioned = light.kind == Light::Kind::Point || light.kind == Light::Kind::Spot;
    const bool directed = light.kind == Light::Kind::Directional || light.kind == Light::Kind::Spot;
    if (directed) {
        JsonReader d = node.child("direction");
        Vec3d dir = d.vec3();
        if (length(dir) == 0) d.fail("the direction must not be zero");
        light.direction = normalize(Vec3d{dir.x, dir.y, dir.z * zSign});
    } else if (node.has("direction")) {
        node.child("direction").fail("only directional and spot lights have a direction");
    }
    if (positioned) {
        Vec3d p = node.child("position").vec3();
        light.position = {p.x, p.y, p.z * zSign};
    } else if (node.has("position")) {
        node.child("position").fail("only point and spot lights have a position");
    }
    if (node.has("range")) {
        if (!positioned) node.child("range").fail("only point and spot lights have a range");
        light.range = node.child("range").numberInRange(0, 1e300, false, true);
    }
    for (const char* key : {"inner_cone_angle", "outer_cone_angle"})
        if (node.has(key) && light.kind != Light::Kind::Spot) node.child(key).fail("only a spot light has a cone");
    if (light.kind == Light::Kind::Spot) {
        if (node.has("outer_cone_angle")) light.outerConeAngle = radians(node.child("outer_cone_angle").numberInRange(0, 90, false, true));
        if (node.has("inner_cone_angle")) {
            JsonReader inner = node.child("inner_cone_angle");
            light.innerConeAngle = radians(inner.numberInRange(0, 90, true, false));
            if (light.innerConeAngle >= light.outerConeAngle) inner.fail("must be smaller than outer_cone_angle");
        }
    }
    if (node.has("color")) light.color = srgbToLinear(node.child("color").colorSrgb()).xyz();
    if (node.has("intensity")) light.intensity = static_cast<float>(node.child("intensity").numberInRange(0, 1e9, true, true));
    return light;
}

std::shared_ptr<const ObjectSpaceMesh> readPrimitive(const JsonReader& object, const std::string& kind) {
    if (kind == "cube") return std::make_shared<ObjectSpaceMesh>(makeCube());
    if (kind == "sphere") {
        int segments = object.has("segments") ? object.child("segments").integerInRange(3, kMaxPrimitiveDivisions) : 48;
        int rings = object.has("rings") ? object.child("rings").integerInRange(2, kMaxPrimitiveDivisions) : 24;
        return std::make_shared<ObjectSpaceMesh>(makeUvSphere(segments, rings));
    }
    if (kind == "plane") {
        int subdivisions = object.has("subdivisions") ? object.child("subdivisions").integerInRange(1, kMaxPrimitiveDivisions) : 1;
        return std::make_shared<ObjectSpaceMesh>(makePlane(subdivisions));
    }
    if (kind == "triangle") {
        std::array<Vec3d, 3> positions{Vec3d{-0.5, -0.5, 0}, Vec3d{0.5, -0.5, 0}, Vec3d{0, 0.5, 0}};
        std::array<Vec4f, 3> colors{Vec4f{1, 1, 1, 1}, Vec4f{1, 1, 1, 1}, Vec4f{1, 1, 1, 1}};
        if (object.has("vertices")) {
            JsonReader v = object.child("vertices");
            if (v.arraySize() != 3) v.fail("expected 3 vertices");
            for (std::size_t i = 0; i < 3; ++i) positions[i] = v.element(i).vec3();
        }
        if (object.has("vertex_colors")) {
            JsonReader c = object.child("vertex_colors");
            if (c.arraySize() != 3) c.fail("expected 3 colours");
            for (std::size_t i = 0; i < 3; ++i) colors[i] = srgbToLinear(c.element(i).colorSrgb());
        }
        if (length(cross(positions[1] - positions[0], positions[2] - positions[0])) == 0) {
            object.child("vertices").fail("the three vertices are collinear");
        }
        return std::make_shared<ObjectSpaceMesh>(makeTriangle(positions, colors));
    }
    object.child("primitive").fail("expected \"cube\", \"sphere\", \"plane\" or \"triangle\", got \"" + kind + "\"");
}

// Lengths: the scene's "units" say what one scene unit is; glTF models are in metres (glTF
// 2.0 §3.4) and are scaled into scene units when included; an object's "units" override.
struct Unit {
    const char* name;
    const char* symbol;
    double metres;
};
constexpr Unit kUnits[] = {
    {"meters", "m", 1.0},          {"centimeters", "cm", 0.01},  {"millimeters", "mm", 0.001},
    {"kilometers", "km", 1000.0},  {"inches", "in", 0.0254},     {"feet", "ft", 0.3048},
    {"yards", "yd", 0.9144},       {"miles", "mi", 1609.344},
};

double metresPer(const JsonReader& node) {
    std::string name = node.string();
    for (const Unit& u : kUnits)
        if (name == u.name || name == u.symbol) return u.metres;
    std::string list;
    for (const Unit& u : kUnits) list += (list.empty() ? "" : ", ") + std::string(u.name) + " (" + u.symbol + ")";
    node.fail("unknown unit \"" + name + "\" (expected one of " + list + ")");
}

MeshInstance readPrimitiveObject(const JsonReader& node, bool leftHanded, double sceneUnit) {
    node.rejectUnknownKeys({"name", "primitive", "transform", "color", "shading", "double_sided", "segments", "rings",
                            "subdivisions", "vertices", "vertex_colors", "units", "metallic", "roughness", "emissive",
                            "emissive_strength"});
    MeshInstance instance;
    std::string kind = node.child("primitive").string();
    instance.name = node.has("name") ? node.child("name").string() : kind;
    instance.mesh = readPrimitive(node, kind);
    for (const char* key : {"segments", "rings"})
        if (node.has(key) && kind != "sphere") node.child(key).fail("only a sphere has this key");
    if (node.has("subdivisions") && kind != "plane") node.child("subdivisions").fail("only a plane has this key");
    for (const char* key : {"vertices", "vertex_colors"})
        if (node.has(key) && kind != "triangle") node.child(key).fail("only a triangle has this key");
    Mat4d model = node.has("transform") ? readTransform(node.child("transform")) : Mat4d::identity();
    if (node.has("units")) model = model * scale(Vec3d{1, 1, 1} * metresPer(node.child("units")) / sceneUnit);
    // Left-handed: world = S · M · object, whose negative determinant also reverses the
    // winding (front faces clockwise in left-handed coordinates, as in Direct3D).
    instance.modelToWorld = leftHanded ? kMirrorZ * model : model;
    Material& material = instance.material;
    material.name = instance.name;
    if (node.has("color")) {
        Vec4f c = srgbToLinear(node.child("color").colorSrgb());
        material.baseColorFactor = c;
        if (c.w < 1) material.alphaMode = AlphaMode::Blend;
    }
    material.shading = ShadingModel::Lambert;
    if (node.has("shading")) {
        JsonReader shading = node.child("shading");
        std::string name = shading.string();
        if (name == "pbr") material.shading = ShadingModel::MetallicRoughness;
        else if (name == "lambert") material.shading = ShadingModel::Lambert;
        else if (name == "unlit") material.shading = ShadingModel::Unlit;
        else shading.fail("expected \"pbr\", \"lambert\" or \"unlit\", got \"" + name + "\"");
    }
    // The metallic-roughness inputs (glTF 2.0 §3.9.2), defaults chosen for a plain coloured
    // object: a dielectric of medium roughness (glTF's own defaults, 1 and 1, are a rough metal).
    material.metallicFactor = 0.0f;
    material.roughnessFactor = 0.5f;
    for (const char* key : {"metallic", "roughness", "emissive", "emissive_strength"}) {
        if (node.has(key) && material.shading == ShadingModel::Unlit) node.child(key).fail("an unlit object has no such input");
    }
    if (node.has("metallic")) material.metallicFactor = static_cast<float>(node.child("metallic").numberInRange(0, 1, true, true));
    if (node.has("roughness")) material.roughnessFactor = static_cast<float>(node.child("roughness").numberInRange(0, 1, true, true));
    if (node.has("emissive")) material.emissiveFactor = srgbToLinear(node.child("emissive").colorSrgb()).xyz();
    if (node.has("emissive_strength")) {
        material.emissiveFactor =
            material.emissiveFactor * static_cast<float>(node.child("emissive_strength").numberInRange(0, 1e9, true, true));
    }
    if (node.has("double_sided")) material.doubleSided = node.child("double_sided").boolean();
    return instance;
}


// {"gltf": "model.glb", "scene": N, "units": "meters", "transform": {...}}: every mesh of
// the glTF scene, placed by the object's transform. In a left-handed scene the model, which
// is right-handed, is first mirrored into left-handed coordinates (world = S·T·S·U·glTF),
// so it looks as authored and only its placement follows the scene's handedness.
void readGltfObject(const JsonReader& node, bool leftHanded, double sceneUnit, const std::string& sceneFile,
                    const InputPolicy& input, Scene& scene) {
    node.rejectUnknownKeys({"name", "gltf", "scene", "units", "transform"});
    JsonReader file = node.child("gltf");
    std::string scheme;
    if (hasUriScheme(file.string(), &scheme)) {
        file.fail("'" + file.string() + "' is refused: \"gltf\" is a path relative to the scene file, not a URI with a scheme (" +
                  scheme + ":)");
    }
    // The included file must lie in the scene file's folder (io/file_confinement.hpp).
    std::filesystem::path path =
        resolveConfinedReference(file.string(), ReferenceSyntax::Path, sceneFile, input.confinement, file.path());
    std::optional<int> sceneIndex;
    if (node.has("scene")) sceneIndex = node.child("scene").integerInRange(0, 1 << 30);
    GltfContent content;
    try {
        content = loadGltfContent(path, sceneIndex, input);
    } catch (const InputError& error) {
        // Name both places: the JSON key that included the file and the element inside it.
        file.fail(error.what());
    }
    double modelUnit = node.has("units") ? metresPer(node.child("units")) : 1.0;  // glTF: metres
    Mat4d place = node.has("transform") ? readTransform(node.child("transform")) : Mat4d::identity();
    Mat4d toScene = place * scale(Vec3d{1, 1, 1} * (modelUnit / sceneUnit));
    if (leftHanded) toScene = kMirrorZ * place * kMirrorZ * scale(Vec3d{1, 1, 1} * (modelUnit / sceneUnit));
    std::string name = node.has("name") ? node.child("name").string() : file.string();
    for (MeshInstance& instance : content.instances) {
        instance.modelToWorld = toScene * instance.modelToWorld;
        instance.name = name + "/" + instance.name;
        if (!instance.modelToWorld.isFinite()) {
            scene.warnings.push_back(sceneFile + ": " + node.path() + ": " + instance.name +
                                     ": its transform overflows (not finite after concatenating the scene's placement, "
                                     "units and the glTF hierarchy); it is not drawn");
            continue;
        }
        scene.instances.push_back(std::move(instance));
    }
    for (Light& light : content.lights) {
        light.position = transformPoint(toScene, light.position);
        light.direction = normalize(transformDirection(toScene, light.direction));
        scene.lights.push_back(light);
    }
    for (std::string& warning : content.warnings) scene.warnings.push_back(std::move(warning));
}

}  // namespace

std::string readTextFile(const std::filesystem::path& path, const InputPolicy& input) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) throw InputError(path.string(), "", "no such file");
    if (std::filesystem::is_directory(path, error)) throw InputError(path.string(), "", "is a directory, not a file");
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    // The text, and the parse tree a few times its size (an estimate).
    if (!error) input.requireMemory(multiplyBytes(size, 5), "reading and parsing the file", path.string(), "");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), "", "cannot open the file for reading");
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw InputError(path.string(), "", "cannot read the file");
    return content.str();
}

Scene loadJsonScene(const std::filesystem::path& path, const InputPolicy& input) {
    return parseJsonScene(readTextFile(path, input), path.string(), input);
}

Scene parseJsonScene(const std::string& text, const std::string& fileName, const InputPolicy& input) {
    checkJsonNesting(text, fileName);
    nlohmann::json document = JsonReader::parseDocument(text, fileName);
    JsonReader root(document, fileName, "");
    root.requireObject();
    root.rejectUnknownKeys({"$schema", "format", "image", "background", "handedness", "units", "camera", "lights", "environment",
                            "objects", "animation"});
    if (root.has("format") && root.child("format").string() != "rasterpipe-scene-1") {
        root.child("format").fail("expected \"rasterpipe-scene-1\"");
    }
    Scene scene;
    scene.sourcePath = fileName;
    if (root.has("image")) {
        JsonReader image = root.child("image");
        image.rejectUnknownKeys({"width", "height", "samples"});
        if (image.has("width")) scene.width = image.child("width").integerInRange(1, kMaxImageDimension);
        if (image.has("height")) scene.height = image.child("height").integerInRange(1, kMaxImageDimension);
        if (image.has("samples")) {
            JsonReader samples = image.child("samples");
            scene.samples = samples.integerInRange(1, kMaxSamplesPerPixel);
            if (!isSupportedSampleCount(scene.samples)) samples.fail("must be 1, 2, 4, 8 or 16");
        }
    }
    if (root.has("background")) scene.background = srgbToLinear(root.child("background").colorSrgb());
    bool leftHanded = false;
    if (root.has("handedness")) {
        std::string h = root.child("handedness").string();
        if (h != "left" && h != "right") root.child("handedness").fail("expected \"left\" or \"right\", got \"" + h + "\"");
        leftHanded = h == "left";
    }
    const double sceneUnit = root.has("units") ? metresPer(root.child("units")) : 1.0;
    double aspect = static_cast<double>(scene.width) / scene.height;
    scene.camera = root.has("camera") ? readCamera(root.child("camera"), aspect, leftHanded)
                                      : readCamera(JsonReader(nlohmann::json::object(), fileName, "camera"), aspect, false);
    if (root.has("lights")) {
        JsonReader lights = root.child("lights");
        for (std::size_t i = 0; i < lights.arraySize(); ++i) scene.lights.push_back(readLight(lights.element(i), leftHanded));
    }
    if (root.has("environment")) {
        // The built-in studio environment as the scene's image-based light (docs/shading.md,
        // "Default lighting"), so that a scene with lights can have it too.
        JsonReader environment = root.child("environment");
        environment.rejectUnknownKeys({"type", "intensity"});
        const std::string type = environment.child("type").string();
        if (type != "studio") environment.child("type").fail("expected \"studio\", got \"" + type + "\"");
        const double intensity = environment.has("intensity") ? environment.child("intensity").numberInRange(0, 1e6, true, true) : 1.0;
        scene.environment = std::make_shared<EnvironmentLight>(makeStudioEnvironment(), static_cast<float>(intensity), 0.0f);
    }
    std::vector<JsonObjectPlacement> placements;
    if (root.has("objects")) {
        JsonReader objects = root.child("objects");
        for (std::size_t i = 0; i < objects.arraySize(); ++i) {
            JsonReader object = objects.element(i);
            object.requireObject();
            placements.push_back({object, scene.instances.size(), 0});
            if (object.has("gltf")) {
                if (object.has("primitive")) object.fail("give either \"primitive\" or \"gltf\", not both");
                readGltfObject(object, leftHanded, sceneUnit, fileName, input, scene);
            } else {
                scene.instances.push_back(readPrimitiveObject(object, leftHanded, sceneUnit));
            }
            placements.back().instanceCount = scene.instances.size() - placements.back().firstInstance;
        }
    }
    if (root.has("animation")) {
        std::optional<JsonReader> camera;
        if (root.has("camera")) camera.emplace(root.child("camera"));
        scene.animation = readJsonAnimation(root.child("animation"), scene, placements, camera ? &*camera : nullptr, leftHanded);
        scene.animation->pose(scene, 0.0);
    }
    return scene;
}

}  // namespace rasterpipe
