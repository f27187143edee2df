#include "json_animation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <rasterpipe/animation/arc_length.hpp>
#include <rasterpipe/animation/easing.hpp>
#include <rasterpipe/animation/position_curve.hpp>
#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/orientation/conversions.hpp>
#include <rasterpipe/orientation/interpolation.hpp>
#include <rasterpipe/orientation/representation_lerp.hpp>
#include <rasterpipe/orientation/spec.hpp>

namespace rasterpipe {

namespace {

enum class Property { Translate, Orientation, Scale, CameraPosition, CameraLookAt };
enum class OrientationMethod { Step, FixedAngles, EulerAngles, AxisAngle, Expmap, Nlerp, Slerp, Squad };

struct Timing {
    double start = 0, end = 0;
    Easing easing;
};

// Normalized progress u ∈ [0, 1] through a track at `time`, eased.
double progress(const Timing& timing, double time) {
    if (timing.end <= timing.start) return 1;
    return timing.easing.distance((time - timing.start) / (timing.end - timing.start));
}

struct PositionTrack {
    Timing timing;
    bool step = false;
    std::vector<double> times;
    std::vector<Vec3d> values;
    std::optional<PositionCurve> curve;
    std::optional<ArcLengthTable> arcLength;  // refers to *curve: built after it, never copied

    Vec3d at(double time) const {
        double u = progress(timing, time);
        if (step) {
            double t = timing.start + u * (timing.end - timing.start);
            std::size_t k = 0;
            while (k + 1 < times.size() && times[k + 1] <= t) ++k;
            return values[k];
        }
        double curveTime = arcLength ? arcLength->timeAtLength(u * arcLength->totalLength())
                                     : timing.start + u * (timing.end - timing.start);
        return curve->position(curveTime);
    }
};

struct OrientationKey {
    Representation representation;
    std::vector<double> values;  // degrees where angles are
    Orientation orientation;
};

struct OrientationTrack {
    Timing timing;
    OrientationMethod method = OrientationMethod::Slerp;
    std::vector<double> times;
    std::vector<OrientationKey> keys;
    std::optional<QuaternionSpline<double>> squad;

    Mat3d at(double time) const {
        double t = timing.start + progress(timing, time) * (timing.end - timing.start);
        std::size_t k = 0;
        while (k + 2 < times.size() && times[k + 1] <= t) ++k;
        if (keys.size() == 1) return keys[0].orientation.matrix;
        double u = std::clamp((t - times[k]) / (times[k + 1] - times[k]), 0.0, 1.0);
        const OrientationKey &a = keys[k], &b = keys[k + 1];
        switch (method) {
            case OrientationMethod::Step: return (u >= 1 ? b : a).orientation.matrix;
            case OrientationMethod::FixedAngles:
            case OrientationMethod::EulerAngles: {
                std::vector<double> v(3);
                for (int i = 0; i < 3; ++i) v[i] = a.values[i] + (b.values[i] - a.values[i]) * u;
                return orientationFromValues(a.representation, v).matrix;
            }
            case OrientationMethod::AxisAngle: {
                auto toAxisAngle = [](const OrientationKey& key) {
                    if (key.representation.kind == Representation::Kind::AxisAngle) {
                        Vec3d axis{key.values[1], key.values[2], key.values[3]};
                        return AxisAngled{radians(key.values[0]), normalize(axis)};
                    }
                    return quaternionToAxisAngle(key.orientation.quaternion);
                };
                return axisAngleToMatrix(lerpAxisAngle(toAxisAngle(a), toAxisAngle(b), u));
            }
            case OrientationMethod::Expmap: {
                auto toExpmap = [](const OrientationKey& key) {
                    if (key.representation.kind == Representation::Kind::ExpMap) return Vec3d{key.values[0], key.values[1], key.values[2]};
                    return quaternionToExpmap(key.orientation.quaternion);
                };
                return expmapToMatrix(lerpExpmap(toExpmap(a), toExpmap(b), u));
            }
            case OrientationMethod::Nlerp: return quaternionToMatrix(nlerp(a.orientation.quaternion, b.orientation.quaternion, u));
            case OrientationMethod::Slerp: return quaternionToMatrix(slerp(a.orientation.quaternion, b.orientation.quaternion, u));
            case OrientationMethod::Squad: return quaternionToMatrix(squad->evaluate(static_cast<double>(k) + u));
        }
        return Mat3d::identity();
    }
};

struct Track {
    int object = -1;  // index into objects; −1: the camera
    Property property = Property::Translate;
    std::shared_ptr<const PositionTrack> position;
    std::shared_ptr<const OrientationTrack> orientation;
};

struct AnimatedObject {
    std::size_t firstInstance = 0, instanceCount = 0;
    Vec3d translate{0, 0, 0}, scale{1, 1, 1};
    Mat3d orientation = Mat3d::identity();
    std::vector<Mat4d> inner;  // per instance: placement⁻¹ · modelToWorld as loaded
};

struct AnimatedCamera {
    Vec3d position{0, 0, 5}, lookAt{0, 0, 0}, up{0, 1, 0};
    std::optional<Mat3d> orientation;
};

class JsonAnimation final : public SceneAnimation {
public:
    std::vector<Track> tracks;
    std::vector<AnimatedObject> objects;
    AnimatedCamera camera;
    double end = 0;

    double endTime() const override { return end; }

    void pose(Scene& scene, double time) const override {
        std::vector<AnimatedObject> posed = objects;
        AnimatedCamera cam = camera;
        bool cameraMoves = false;
        for (const Track& track : tracks) {
            AnimatedObject* object = track.object >= 0 ? &posed[static_cast<std::size_t>(track.object)] : nullptr;
            cameraMoves = cameraMoves || !object;
            switch (track.property) {
                case Property::Translate: object->translate = track.position->at(time); break;
                case Property::Scale: object->scale = track.position->at(time); break;
                case Property::Orientation:
                    if (object) object->orientation = track.orientation->at(time);
                    else cam.orientation = track.orientation->at(time);
                    break;
                case Property::CameraPosition: cam.position = track.position->at(time); break;
                case Property::CameraLookAt: cam.lookAt = track.position->at(time); break;
            }
        }
        for (const AnimatedObject& object : posed) {
            Mat4d placement = translate(object.translate) * Mat4d::fromMat3(object.orientation) * rasterpipe::scale(object.scale);
            for (std::size_t i = 0; i < object.instanceCount; ++i)
                scene.instances[object.firstInstance + i].modelToWorld = placement * object.inner[i];
        }
        if (!cameraMoves) return;
        scene.camera.cameraToWorld = cam.orientation ? translate(cam.position) * Mat4d::fromMat3(*cam.orientation)
                                                     : lookAtCameraToWorld(cam.position, cam.lookAt, cam.up);
    }
};

Timing readTiming(const JsonReader& track, const std::vector<double>& times) {
    Timing timing{times.front(), times.back(), {}};
    if (track.has("ease")) {
        std::string ease = track.child("ease").string();
        if (ease == "none") timing.easing.kind = EaseKind::None;
        else if (ease == "sine") timing.easing.kind = EaseKind::Sine;
        else if (ease == "constant-acceleration") timing.easing.kind = EaseKind::ConstantAcceleration;
        else track.child("ease").fail("expected none, sine or constant-acceleration, got \"" + ease + "\"");
    }
    for (const char* key : {"accelerate_until", "decelerate_from"})
        if (track.has(key) && timing.easing.kind != EaseKind::ConstantAcceleration) track.child(key).fail("only for \"ease\": \"constant-acceleration\"");
    if (track.has("accelerate_until")) timing.easing.accelerateUntil = track.child("accelerate_until").numberInRange(0, 1, true, true);
    if (track.has("decelerate_from")) timing.easing.decelerateFrom = track.child("decelerate_from").numberInRange(0, 1, true, true);
    if (timing.easing.accelerateUntil > timing.easing.decelerateFrom) track.fail("accelerate_until must not be after decelerate_from");
    return timing;
}

std::shared_ptr<const PositionTrack> readPositionTrack(const JsonReader& track, const std::vector<double>& times) {
    auto result = std::make_shared<PositionTrack>();
    result->timing = readTiming(track, times);
    result->times = times;
    JsonReader values = track.child("values");
    for (std::size_t i = 0; i < values.arraySize(); ++i) result->values.push_back(values.element(i).vec3());
    std::string method = track.has("interpolation") ? track.child("interpolation").string() : "linear";
    bool arcLength = false;
    if (track.has("speed")) {
        std::string speed = track.child("speed").string();
        if (speed != "keys" && speed != "arc-length") track.child("speed").fail("expected keys or arc-length, got \"" + speed + "\"");
        arcLength = speed == "arc-length";
    }
    if (method == "step") {
        if (arcLength) track.child("speed").fail("a step track has no curve to measure");
        result->step = true;
        if (result->values.size() != times.size()) values.fail("expected one value per time");
        return result;
    }
    CurveKind kind;
    if (method == "linear") kind = CurveKind::Linear;
    else if (method == "catmull-rom") kind = CurveKind::CatmullRom;
    else if (method == "bezier") kind = CurveKind::Bezier;
    else track.child("interpolation").fail("expected step, linear, catmull-rom or bezier for a position, got \"" + method + "\"");
    try {
        result->curve.emplace(kind, times, result->values);
    } catch (const std::invalid_argument& error) {
        values.fail(error.what());
    }
    if (arcLength) result->arcLength.emplace(*result->curve);
    return result;
}

std::shared_ptr<const OrientationTrack> readOrientationTrack(const JsonReader& track, const std::vector<double>& times) {
    auto result = std::make_shared<OrientationTrack>();
    result->timing = readTiming(track, times);
    result->times = times;
    if (track.has("speed")) track.child("speed").fail("arc-length speed is for positions");
    JsonReader values = track.child("values");
    if (values.arraySize() != times.size()) values.fail("expected one value per time");
    for (std::size_t i = 0; i < values.arraySize(); ++i) {
        JsonReader value = values.element(i);
        value.requireObject();
        if (value.value().size() != 1) value.fail("expected exactly one representation, e.g. {\"fixed-xyz\": [0, 90, 0]}");
        std::string key = value.value().begin().key();
        OrientationKey k;
        try {
            k.representation = parseRepresentation(key);
            k.values = value.child(key).numbers();
            k.orientation = orientationFromValues(k.representation, k.values);
        } catch (const InputError& error) {
            value.fail(error.problem());
        }
        result->keys.push_back(std::move(k));
    }
    std::string method = track.has("interpolation") ? track.child("interpolation").string() : "slerp";
    static const std::pair<const char*, OrientationMethod> kMethods[] = {
        {"step", OrientationMethod::Step},       {"fixed-angles", OrientationMethod::FixedAngles},
        {"euler-angles", OrientationMethod::EulerAngles}, {"axis-angle", OrientationMethod::AxisAngle},
        {"expmap", OrientationMethod::Expmap},   {"nlerp", OrientationMethod::Nlerp},
        {"slerp", OrientationMethod::Slerp},     {"squad", OrientationMethod::Squad}};
    bool found = false;
    for (const auto& [name, m] : kMethods)
        if (method == name) result->method = m, found = true;
    if (!found) {
        track.child("interpolation").fail("expected step, fixed-angles, euler-angles, axis-angle, expmap, nlerp, slerp or squad for an orientation, got \"" + method + "\"");
    }
    if (result->method == OrientationMethod::FixedAngles || result->method == OrientationMethod::EulerAngles) {
        auto wanted = result->method == OrientationMethod::FixedAngles ? Representation::Kind::Fixed : Representation::Kind::Euler;
        for (std::size_t i = 0; i < result->keys.size(); ++i) {
            if (result->keys[i].representation.kind != wanted || !(result->keys[i].representation == result->keys[0].representation)) {
                values.element(i).fail(std::string("every key of a ") + method + " track must be " +
                                       (wanted == Representation::Kind::Fixed ? "fixed" : "euler") + "-ORDER with the first key's ORDER");
            }
        }
    }
    if (result->method == OrientationMethod::Squad) {
        std::vector<Quaterniond> quaternions;
        for (const auto& k : result->keys) quaternions.push_back(k.orientation.quaternion);
        result->squad.emplace(std::move(quaternions));
    }
    return result;
}

}  // namespace

std::shared_ptr<const SceneAnimation> readJsonAnimation(const JsonReader& node, const Scene& scene,
                                                        const std::vector<JsonObjectPlacement>& objects,
                                                        const JsonReader* camera, bool leftHanded) {
    node.rejectUnknownKeys({"tracks"});
    if (leftHanded) node.fail("animation tracks need a right-handed scene");
    auto animation = std::make_shared<JsonAnimation>();
    std::vector<int> animatedIndex(objects.size(), -1);
    JsonReader tracks = node.child("tracks");
    for (std::size_t i = 0; i < tracks.arraySize(); ++i) {
        JsonReader track = tracks.element(i);
        track.rejectUnknownKeys({"target", "property", "interpolation", "times", "values", "speed", "ease", "accelerate_until", "decelerate_from"});
        std::string target = track.child("target").string();
        std::string property = track.child("property").string();
        std::vector<double> times = track.child("times").numbers();
        if (times.empty()) track.child("times").fail("expected at least one key time");
        for (std::size_t k = 1; k < times.size(); ++k)
            if (!(times[k] > times[k - 1])) track.child("times").fail("key times must strictly increase");
        Track t;
        if (target == "camera") {
            if (property == "position") t.property = Property::CameraPosition;
            else if (property == "look_at") t.property = Property::CameraLookAt;
            else if (property == "orientation") t.property = Property::Orientation;
            else track.child("property").fail("a camera track animates position, look_at or orientation, got \"" + property + "\"");
        } else {
            std::size_t found = objects.size();
            for (std::size_t o = 0; o < objects.size(); ++o) {
                if (objects[o].object.has("name") && objects[o].object.child("name").string() == target) {
                    if (found != objects.size()) track.child("target").fail("two objects are named \"" + target + "\"");
                    found = o;
                }
            }
            if (found == objects.size()) track.child("target").fail("no object is named \"" + target + "\"");
            if (property == "translate") t.property = Property::Translate;
            else if (property == "orientation") t.property = Property::Orientation;
            else if (property == "scale") t.property = Property::Scale;
            else track.child("property").fail("an object track animates translate, orientation or scale, got \"" + property + "\"");
            if (animatedIndex[found] < 0) {
                const JsonObjectPlacement& placement = objects[found];
                AnimatedObject object;
                object.firstInstance = placement.firstInstance;
                object.instanceCount = placement.instanceCount;
                if (placement.object.has("transform")) {
                    JsonReader transform = placement.object.child("transform");
                    if (transform.has("matrix")) transform.fail("an animated object's transform must be translate, orientation and scale");
                    if (transform.has("translate")) object.translate = transform.child("translate").vec3();
                    if (transform.has("orientation")) {
                        JsonReader o = transform.child("orientation");
                        o.requireObject();
                        if (o.value().size() == 1 && o.value().begin().key() == "look-at") o.fail("an animated object's orientation must not be a look-at");
                    }
                    if (transform.has("scale")) {
                        JsonReader sc = transform.child("scale");
                        object.scale = sc.value().is_number() ? Vec3d{sc.number(), sc.number(), sc.number()} : sc.vec3();
                    }
                }
                // The loaded placement T·R·S; what follows it in each instance's TM (units,
                // a glTF's own hierarchy) is kept as `inner`.
                if (placement.object.has("transform") && placement.object.child("transform").has("orientation")) {
                    JsonReader o = placement.object.child("transform").child("orientation");
                    std::string key = o.value().begin().key();
                    try {
                        object.orientation = orientationMatrixFromValues(key, o.child(key).numbers());
                    } catch (const InputError& error) {
                        o.fail(error.problem());
                    }
                }
                Mat4d rest = translate(object.translate) * Mat4d::fromMat3(object.orientation) * scale(object.scale);
                Mat4d restInverse = rest.inverse();
                for (std::size_t k = 0; k < object.instanceCount; ++k)
                    object.inner.push_back(restInverse * scene.instances[object.firstInstance + k].modelToWorld);
                animatedIndex[found] = static_cast<int>(animation->objects.size());
                animation->objects.push_back(std::move(object));
            }
            t.object = animatedIndex[found];
        }
        if (t.property == Property::Orientation) t.orientation = readOrientationTrack(track, times);
        else t.position = readPositionTrack(track, times);
        animation->end = std::max(animation->end, times.back());
        animation->tracks.push_back(std::move(t));
    }
    if (camera) {
        if (camera->has("position")) animation->camera.position = camera->child("position").vec3();
        if (camera->has("look_at")) animation->camera.lookAt = camera->child("look_at").vec3();
        if (camera->has("up")) animation->camera.up = camera->child("up").vec3();
        if (camera->has("orientation")) {
            JsonReader o = camera->child("orientation");
            std::string key = o.value().begin().key();
            if (key != "look-at") animation->camera.orientation = orientationMatrixFromValues(key, o.child(key).numbers());
        }
    }
    return animation;
}

}  // namespace rasterpipe
