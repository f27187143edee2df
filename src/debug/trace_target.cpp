#include <rasterpipe/debug/trace_target.hpp>

#include <charconv>
#include <string_view>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::debug {

namespace {

bool parseNonNegative(std::string_view text, long long& value) {
    if (text.empty()) return false;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size() && value >= 0;
}

}  // namespace

PixelSelection parsePixelSelection(const std::string& option, const std::string& text, const Scene& scene) {
    std::size_t comma = text.find(',');
    long long x = 0, y = 0;
    if (comma == std::string::npos || !parseNonNegative(std::string_view(text).substr(0, comma), x) ||
        !parseNonNegative(std::string_view(text).substr(comma + 1), y)) {
        throw InputError("", option, "expected X,Y (two non-negative integers), got '" + text + "'");
    }
    if (x >= scene.width || y >= scene.height) {
        throw InputError("", option, "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                                         std::to_string(scene.width) + "x" + std::to_string(scene.height) + " image");
    }
    return {static_cast<int>(x), static_cast<int>(y)};
}

TriangleSelection parseTriangleSelection(const std::string& option, const std::string& text, const Scene& scene) {
    std::size_t last = text.rfind(':');
    std::size_t middle = last == std::string::npos || last == 0 ? std::string::npos : text.rfind(':', last - 1);
    long long primitive = 0, index = 0;
    if (middle == std::string::npos || middle == 0 ||
        !parseNonNegative(std::string_view(text).substr(middle + 1, last - middle - 1), primitive) ||
        !parseNonNegative(std::string_view(text).substr(last + 1), index)) {
        throw InputError("", option, "expected MESH:PRIMITIVE:INDEX (e.g. 'red cube:0:3' or '1:0:3'), got '" + text + "'");
    }
    std::string mesh = text.substr(0, middle);
    long long meshIndex = -1;
    std::size_t instance = 0;
    if (parseNonNegative(mesh, meshIndex)) {
        if (static_cast<std::size_t>(meshIndex) >= scene.instances.size()) {
            throw InputError("", option, "instance " + mesh + " does not exist: the scene has " +
                                             std::to_string(scene.instances.size()) + " instances");
        }
        std::size_t first = static_cast<std::size_t>(meshIndex);
        instance = first + static_cast<std::size_t>(primitive);
        if (instance >= scene.instances.size() || scene.instances[instance].name != scene.instances[first].name) {
            throw InputError("", option, "instance " + mesh + " ('" + scene.instances[first].name + "') has no primitive " +
                                             std::to_string(primitive));
        }
    } else {
        std::size_t found = 0;
        bool any = false;
        for (std::size_t i = 0; i < scene.instances.size(); ++i) {
            if (scene.instances[i].name != mesh) continue;
            if (found == static_cast<std::size_t>(primitive)) {
                instance = i;
                any = true;
                break;
            }
            ++found;
        }
        if (!any) {
            if (found == 0) {
                std::string names;
                for (std::size_t i = 0; i < scene.instances.size(); ++i) {
                    names += (i ? ", " : "") + std::to_string(i) + " '" + scene.instances[i].name + "'";
                }
                throw InputError("", option, "no instance is named '" + mesh + "'; the instances are " + names);
            }
            throw InputError("", option, "'" + mesh + "' has " + std::to_string(found) + " primitive" +
                                             (found == 1 ? "" : "s") + ", not " + std::to_string(primitive + 1));
        }
    }
    const MeshInstance& chosen = scene.instances[instance];
    if (!chosen.mesh || chosen.mesh->topology != Topology::Triangles) {
        throw InputError("", option, "instance " + std::to_string(instance) + " '" + chosen.name + "' is not a triangle mesh");
    }
    std::size_t triangles = chosen.mesh->indices.size() / 3;
    if (static_cast<std::size_t>(index) >= triangles) {
        throw InputError("", option, "instance " + std::to_string(instance) + " '" + chosen.name + "' has " +
                                         std::to_string(triangles) + " triangles (0.." + std::to_string(triangles - 1) +
                                         "), not " + std::to_string(index + 1));
    }
    return {instance, static_cast<std::uint32_t>(index)};
}

}  // namespace rasterpipe::debug
