// The glTF entry points: tinygltf loading, the node hierarchy, cameras and lights.
#include <rasterpipe/gltf/gltf_scene.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

#include "gltf_animator.hpp"
#include "gltf_document_checks.hpp"
#include "gltf_geometry.hpp"
#include "gltf_images.hpp"
#include "gltf_materials.hpp"
#include "gltf_node_transform.hpp"
#include "gltf_source.hpp"

namespace rasterpipe {

namespace {

using gltf::ImageDecoder;

// Extensions whose absence would change the picture and that rasterpipe implements.
const char* const kSupportedExtensions[] = {
    "KHR_materials_unlit",     "KHR_texture_transform",           "KHR_lights_punctual",
    "KHR_mesh_quantization",   "KHR_materials_emissive_strength",
};

// More vertices than this across one scene is an absurd count (several GB of vertices).
constexpr std::size_t kMaxSceneVertices = std::size_t{1} << 27;

// Deeper node hierarchies than this are refused (docs/reliability.md, "Limits"): the walk
// below does not recurse, but nothing authored is this deep.
constexpr std::size_t kMaxNodeDepth = 1024;

// The automatic camera's vertical field of view.
constexpr double kAutoCameraFovYDegrees = 40.0;

std::string indexPlace(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

Camera cameraFrom(const tinygltf::Camera& c, const std::string& file, const std::string& place) {
    Camera camera;
    if (c.type == "perspective") {
        const auto& p = c.perspective;
        camera.kind = ProjectionKind::Perspective;
        if (!(p.yfov > 0 && p.yfov < std::numbers::pi)) throw InputError(file, place + ".perspective.yfov", "must be in (0, π)");
        if (!(p.znear > 0)) throw InputError(file, place + ".perspective.znear", "must be greater than 0");
        if (p.aspectRatio < 0) throw InputError(file, place + ".perspective.aspectRatio", "must be greater than 0");
        camera.yfov = p.yfov;
        camera.znear = p.znear;
        if (p.aspectRatio > 0) camera.aspectRatio = p.aspectRatio;
        // tinygltf reads an absent zfar as 0: the infinite projection (§3.10.3.1).
        camera.zfar = p.zfar > 0 ? p.zfar : std::numeric_limits<double>::infinity();
        if (!(camera.zfar > camera.znear)) throw InputError(file, place + ".perspective.zfar", "must be greater than znear");
    } else if (c.type == "orthographic") {
        const auto& o = c.orthographic;
        camera.kind = ProjectionKind::Orthographic;
        if (o.xmag == 0 || o.ymag == 0) throw InputError(file, place + ".orthographic", "xmag and ymag must not be zero");
        if (o.znear < 0) throw InputError(file, place + ".orthographic.znear", "must not be negative");
        if (!(o.zfar > o.znear)) throw InputError(file, place + ".orthographic.zfar", "must be greater than znear");
        camera.xmag = o.xmag;
        camera.ymag = o.ymag;
        camera.znear = o.znear;
        camera.zfar = o.zfar;
    } else {
        throw InputError(file, place + ".type", "expected \"perspective\" or \"orthographic\", got \"" + c.type + "\"");
    }
    return camera;
}

Light lightFrom(const tinygltf::Model& model, int index, const Mat4d& world, const std::string& file,
                const std::string& place) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.lights.size()) {
        throw InputError(file, place, "light " + std::to_string(index) + " does not exist");
    }
    const tinygltf::Light& l = model.lights[static_cast<std::size_t>(index)];
    const std::string lightPlace = "extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
    Light light;
    if (l.color.size() == 3) {
        light.color = {static_cast<float>(l.color[0]), static_cast<float>(l.color[1]), static_cast<float>(l.color[2])};
    }
    if (!std::isfinite(l.intensity) || l.intensity < 0) throw InputError(file, lightPlace + ".intensity", "must be ≥ 0");
    light.intensity = static_cast<float>(l.intensity);
    if (l.type == "directional") {
        light.kind = Light::Kind::Directional;
        // §KHR_lights_punctual: the light points down its node's −z.
        light.direction = normalize(transformDirection(world, Vec3d{0, 0, -1}));
    } else if (l.type == "point" || l.type == "spot") {
        light.kind = l.type == "spot" ? Light::Kind::Spot : Light::Kind::Point;
        light.position = transformPoint(world, Vec3d{0, 0, 0});
        // A spot light's cone points down the node's −z too. The node's scale moves and turns
        // the light but changes none of its properties (range, cone angles, intensity).
        light.direction = normalize(transformDirection(world, Vec3d{0, 0, -1}));
        if (!std::isfinite(l.range) || l.range < 0) throw InputError(file, lightPlace + ".range", "must be > 0");
        if (l.range > 0) light.range = l.range;  // tinygltf: 0 when absent, i.e. infinite
        if (l.type == "spot") {
            const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
            constexpr double kHalfPi = 1.5707963267948966;
            if (!std::isfinite(outer) || outer <= 0 || outer > kHalfPi) {
                throw InputError(file, lightPlace + ".spot.outerConeAngle", "must be in (0, π/2]");
            }
            if (!std::isfinite(inner) || inner < 0 || inner >= outer) {
                throw InputError(file, lightPlace + ".spot.innerConeAngle", "must be in [0, outerConeAngle)");
            }
            light.innerConeAngle = inner;
            light.outerConeAngle = outer;
        }
    } else {
        throw InputError(file, lightPlace + ".type", "expected directional, point or spot, got \"" + l.type + "\"");
    }
    return light;
}

bool isSupportedExtension(const std::string& name) {
    return std::find(std::begin(kSupportedExtensions), std::end(kSupportedExtensions), name) != std::end(kSupportedExtensions);
}

tinygltf::Model loadModel(const std::filesystem::path& path, ImageDecoder& images, const InputPolicy& policy,
                          std::vector<std::string>& warnings) {
    const std::string file = path.string();
    // The file is read, and its JSON vetted, before tinygltf sees it (gltf_source.hpp,
    // gltf_document_checks.hpp); every file it names is read through GltfFileAccess.
    gltf::GltfSource source = gltf::readGltfSource(path, policy, warnings);
    gltf::checkGltfDocument(source.json, path, policy);
    tinygltf::TinyGLTF loader;
    gltf::GltfFileAccess files(path, policy);
    files.install(loader);
    images.install(loader);
    tinygltf::Model model;
    std::string err, warn;
    // The base folder is empty: the callbacks resolve every URI relative to the glTF file.
    bool ok = source.binary
                  ? loader.LoadBinaryFromMemory(&model, &err, &warn, source.bytes.data(),
                                                static_cast<unsigned int>(source.bytes.size()), "")
                  : loader.LoadASCIIFromString(&model, &err, &warn, source.json.data(),
                                               static_cast<unsigned int>(source.json.size()), "");
    files.rethrowRefusal();
    auto trim = [](std::string s) {
        while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
        for (char& c : s)
            if (c == '\n') c = ';';
        return s;
    };
    if (!ok) throw InputError(file, "", "tinygltf rejects the file: " + trim(err.empty() ? warn : err));
    images.finish(model);
    // tinygltf's notes on images it could not load are said better, once, by the material
    // that loses its texture (gltf_materials.cpp); the rest are passed on.
    std::string notes;
    std::istringstream lines(warn);
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line.rfind("File not found : ", 0) == 0 || line.rfind("Failed to load external 'uri' for image", 0) == 0) continue;
        notes += (notes.empty() ? "" : "\n") + line;
    }
    if (!notes.empty()) warnings.push_back(file + ": tinygltf: " + trim(notes));
    for (std::size_t i = 0; i < model.extensionsRequired.size(); ++i) {
        const std::string& name = model.extensionsRequired[i];
        if (!isSupportedExtension(name)) {
            throw InputError(file, indexPlace("extensionsRequired", i),
                             "the file requires the extension " + name + ", which rasterpipe does not implement");
        }
    }
    // An extension used but not required is one the file renders without (glTF 2.0 §3.12),
    // but not as its author saw it: say so, once per extension.
    for (std::size_t i = 0; i < model.extensionsUsed.size(); ++i) {
        const std::string& name = model.extensionsUsed[i];
        if (!isSupportedExtension(name)) {
            warnings.push_back(file + ": " + indexPlace("extensionsUsed", i) + ": the extension " + name +
                               " is not implemented; the file is rendered without it");
        }
    }
    return model;
}

}  // namespace

GltfContent loadGltfContent(const std::filesystem::path& path, std::optional<int> sceneIndex, const InputPolicy& input,
                            const std::optional<std::string>& animation) {
    const std::string file = path.string();
    GltfContent content;
    ImageDecoder images(file, input);
    tinygltf::Model model = loadModel(path, images, input, content.warnings);

    // The roots: the chosen scene's nodes; without any scene, every node without a parent.
    std::vector<int> roots;
    if (sceneIndex) {
        if (*sceneIndex < 0 || static_cast<std::size_t>(*sceneIndex) >= model.scenes.size()) {
            throw InputError(file, "--scene", "scene " + std::to_string(*sceneIndex) + " does not exist (the file has " +
                                                  std::to_string(model.scenes.size()) + ")");
        }
    }
    int chosen = sceneIndex ? *sceneIndex : model.defaultScene;
    if (chosen >= static_cast<int>(model.scenes.size())) {
        throw InputError(file, "scene", "scene " + std::to_string(chosen) + " does not exist");
    }
    if (chosen < 0 && !model.scenes.empty()) chosen = 0;
    if (chosen >= 0) {
        roots = model.scenes[static_cast<std::size_t>(chosen)].nodes;
    } else {
        std::vector<bool> isChild(model.nodes.size(), false);
        for (const auto& node : model.nodes)
            for (int c : node.children)
                if (c >= 0 && static_cast<std::size_t>(c) < model.nodes.size()) isChild[static_cast<std::size_t>(c)] = true;
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!isChild[i]) roots.push_back(static_cast<int>(i));
        if (!roots.empty()) content.warnings.push_back(file + ": the file has no scene; rendering every root node");
    }

    // Depth-first, children in order, with an explicit stack (a deep hierarchy must not
    // overflow the call stack). Each node may be reached once: a second visit means a cycle
    // or a node with two parents, which §3.5.3 forbids.
    std::vector<bool> visited(model.nodes.size(), false);
    std::map<std::pair<int, int>, std::shared_ptr<const ObjectSpaceMesh>> meshes;
    std::map<int, Material> materials;
    std::size_t totalVertices = 0;
    gltf::NonFiniteTally nonFinite;
    std::vector<gltf::InstanceSource> sources;  // parallel to content.instances, for the animator
    std::vector<int> lightNodes;                // parallel to content.lights, likewise
    struct Pending {
        int node;
        Mat4d parentToWorld;
        std::string reachedFrom;
        std::size_t depth;
    };
    std::vector<Pending> stack;
    for (std::size_t i = roots.size(); i-- > 0;) stack.push_back({roots[i], Mat4d::identity(), "scenes[" + std::to_string(chosen) + "].nodes[" + std::to_string(i) + "]", 1});
    while (!stack.empty()) {
        Pending item = std::move(stack.back());
        stack.pop_back();
        if (item.node < 0 || static_cast<std::size_t>(item.node) >= model.nodes.size()) {
            throw InputError(file, item.reachedFrom, "node " + std::to_string(item.node) + " does not exist");
        }
        const std::size_t n = static_cast<std::size_t>(item.node);
        const std::string place = indexPlace("nodes", n);
        if (visited[n]) {
            throw InputError(file, place, "is reached twice (from " + item.reachedFrom +
                                              "): the node hierarchy has a cycle or a node with two parents (§3.5.3)");
        }
        visited[n] = true;
        if (item.depth > kMaxNodeDepth) {
            throw InputError(file, place, "the node hierarchy is more than " + std::to_string(kMaxNodeDepth) +
                                              " levels deep (a fixed limit, docs/reliability.md, \"Limits\")");
        }
        const tinygltf::Node& node = model.nodes[n];
        const Mat4d world = item.parentToWorld * gltf::composeLocalTransform(gltf::readNodeTrs(node, file, place));
        if (!world.isFinite()) {
            content.warnings.push_back(file + ": " + place + ": its world transform overflows (not finite after "
                                       "concatenating its ancestors' transforms); the node and its children are not drawn");
            continue;
        }
        if (node.mesh >= 0) {
            if (static_cast<std::size_t>(node.mesh) >= model.meshes.size()) {
                throw InputError(file, place + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
            }
            // A singular TM hides the mesh — unless an animation may make it regular (a scale
            // animated up from 0) or a skin places the mesh instead (§3.7.3.3): then the
            // animator draws nothing while it is singular (gltf_animator.hpp).
            const bool mayBecomeDrawable = !model.animations.empty() || node.skin >= 0;
            if (world.upperLeft3x3().determinant() == 0 && !mayBecomeDrawable) {
                content.warnings.push_back(file + ": " + place + ": its world transform is singular; its mesh is not drawn");
            } else {
                const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
                for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
                    const std::string primitivePlace = indexPlace("meshes", static_cast<std::size_t>(node.mesh)) + "." + indexPlace("primitives", p);
                    auto key = std::make_pair(node.mesh, static_cast<int>(p));
                    auto it = meshes.find(key);
                    if (it == meshes.end()) {
                        auto read = gltf::readPrimitive(model, mesh.primitives[p], file, primitivePlace, input, content.warnings,
                                                        nonFinite);
                        if (read) {
                            read->name = mesh.name.empty() ? primitivePlace : mesh.name;
                            totalVertices += read->vertices.size();
                            if (totalVertices > kMaxSceneVertices) {
                                throw InputError(file, primitivePlace, "the scene holds an absurd number of vertices (more than " +
                                                                           std::to_string(kMaxSceneVertices) + ")");
                            }
                        }
                        it = meshes.emplace(key, std::move(read)).first;
                    }
                    if (!it->second) continue;
                    const int materialIndex = mesh.primitives[p].material;
                    auto m = materials.find(materialIndex);
                    if (m == materials.end()) {
                        if (materialIndex >= static_cast<int>(model.materials.size())) {
                            throw InputError(file, primitivePlace + ".material", "material " + std::to_string(materialIndex) + " does not exist");
                        }
                        m = materials.emplace(materialIndex, gltf::readMaterial(model, materialIndex, images, file, content.warnings)).first;
                    }
                    MeshInstance instance;
                    instance.name = node.name.empty() ? place : node.name;
                    instance.mesh = it->second;
                    instance.modelToWorld = world;
                    instance.material = m->second;
                    content.instances.push_back(std::move(instance));
                    sources.push_back({item.node, node.mesh, static_cast<int>(p)});
                }
            }
        }
        if (node.camera >= 0) {
            if (static_cast<std::size_t>(node.camera) >= model.cameras.size()) {
                throw InputError(file, place + ".camera", "camera " + std::to_string(node.camera) + " does not exist");
            }
            const tinygltf::Camera& c = model.cameras[static_cast<std::size_t>(node.camera)];
            GltfCameraInstance instance;
            instance.cameraIndex = node.camera;
            instance.node = item.node;
            instance.name = c.name.empty() ? node.name : c.name;
            instance.nodeName = node.name;
            instance.camera = cameraFrom(c, file, indexPlace("cameras", static_cast<std::size_t>(node.camera)));
            instance.camera.cameraToWorld = gltf::rigidPart(world);
            content.cameras.push_back(std::move(instance));
        }
        auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end()) {
            const std::string lightPlace = place + ".extensions.KHR_lights_punctual.light";
            if (!light->second.Has("light") || !light->second.Get("light").IsInt()) {
                throw InputError(file, lightPlace, "expected the index of a light");
            }
            content.lights.push_back(lightFrom(model, light->second.Get("light").Get<int>(), world, file, lightPlace));
            lightNodes.push_back(item.node);
        }
        for (std::size_t c = node.children.size(); c-- > 0;) {
            stack.push_back({node.children[c], world, place + ".children[" + std::to_string(c) + "]", item.depth + 1});
        }
    }
    if (nonFinite.vertices > 0) content.warnings.push_back(nonFinite.warning(file));
    // Skins, morph targets and animations (gltf_animator.hpp): the instances as at time 0.
    content.animator = gltf::buildGltfAnimator(model, content.instances, sources, lightNodes, animation, file, content.warnings);
    if (content.animator) content.animator->poseInstances(content.instances, 0.0);
    return content;
}

Camera frameBoundingSphere(const std::vector<MeshInstance>& instances, double aspect) {
    // The sphere around the world-space bounding box of every vertex.
    WorldBounds bounds = worldBounds(instances);
    bool any = !bounds.empty();
    Vec3d centre = any ? bounds.centre() : Vec3d{0, 0, 0};
    double radius = any ? length(bounds.hi - bounds.lo) * 0.5 : 1.0;
    if (!(radius > 0)) radius = 1.0;
    Camera camera;
    camera.kind = ProjectionKind::Perspective;
    camera.yfov = kAutoCameraFovYDegrees * std::numbers::pi / 180.0;
    // The smaller of the two half-angles decides the distance at which the sphere fits.
    double halfY = camera.yfov / 2;
    double halfX = std::atan(std::tan(halfY) * aspect);
    double distance = radius / std::sin(std::min(halfX, halfY));
    camera.znear = std::max(distance - radius, distance * 1e-3) * 0.9;
    camera.zfar = (distance + radius) * 1.1;
    camera.cameraToWorld = translate(centre + Vec3d{0, 0, distance});
    return camera;
}

Scene loadGltfScene(const std::filesystem::path& path, const GltfLoadOptions& options,
                    const std::optional<std::string>& animation) {
    const std::string file = path.string();
    GltfContent content = loadGltfContent(path, options.sceneIndex, options.input, animation);
    Scene scene;
    scene.sourcePath = file;
    scene.instances = std::move(content.instances);
    scene.lights = std::move(content.lights);
    scene.warnings = std::move(content.warnings);
    const GltfCameraInstance* chosen = nullptr;
    if (options.camera) {
        const std::string& wanted = *options.camera;
        bool numeric = !wanted.empty() && std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); });
        for (const auto& c : content.cameras) {
            if (numeric ? std::to_string(c.cameraIndex) == wanted : (c.name == wanted || c.nodeName == wanted)) {
                chosen = &c;
                break;
            }
        }
        if (!chosen) {
            std::string list;
            for (const auto& c : content.cameras) list += (list.empty() ? "" : ", ") + std::to_string(c.cameraIndex) + (c.name.empty() ? "" : " (" + c.name + ")");
            throw InputError(file, "--camera", "no camera '" + wanted + "' in the scene (" +
                                                   (list.empty() ? std::string("it has none") : "it has " + list) + ")");
        }
    } else if (!content.cameras.empty()) {
        chosen = &content.cameras.front();
    }
    if (chosen) {
        scene.camera = chosen->camera;
        if (scene.camera.aspectRatio) {
            scene.width = 640;
            scene.height = std::max(1, static_cast<int>(std::lround(640 / *scene.camera.aspectRatio)));
        }
    } else {
        scene.camera = frameBoundingSphere(scene.instances, static_cast<double>(scene.width) / scene.height);
    }
    if (content.animator) {
        auto posing = content.animator->withCamera(chosen ? chosen->node : -1);
        posing->pose(scene, 0.0);
        scene.animation = std::move(posing);
    }
    return scene;
}

}  // namespace rasterpipe
