#include "gltf_node_transform.hpp"

#include <cmath>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/transforms.hpp>

namespace rasterpipe::gltf {

namespace {

double checkedNumber(double v, const std::string& file, const std::string& place) {
    if (!std::isfinite(v)) throw InputError(file, place, "expected a finite number");
    return v;
}

}  // namespace

NodeTrs readNodeTrs(const tinygltf::Node& node, const std::string& file, const std::string& place) {
    NodeTrs trs;
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) throw InputError(file, place + ".matrix", "expected 16 numbers");
        if (!node.translation.empty() || !node.rotation.empty() || !node.scale.empty()) {
            throw InputError(file, place, "has both a matrix and TRS properties (§3.5.2 allows one or the other)");
        }
        double values[16];
        for (int i = 0; i < 16; ++i) values[i] = checkedNumber(node.matrix[i], file, place + ".matrix");
        trs.matrix = Mat4d::fromColumnMajor(values);
        if (!trs.matrix.isAffine()) throw InputError(file, place + ".matrix", "the last row must be 0, 0, 0, 1 (§3.5.2)");
        trs.hasMatrix = true;
        return trs;
    }
    if (!node.translation.empty()) {
        if (node.translation.size() != 3) throw InputError(file, place + ".translation", "expected 3 numbers");
        for (int i = 0; i < 3; ++i) trs.translation[i] = checkedNumber(node.translation[i], file, place + ".translation");
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4) throw InputError(file, place + ".rotation", "expected 4 numbers (x, y, z, w)");
        double len = 0;
        for (int i = 0; i < 4; ++i) {
            trs.rotation[i] = checkedNumber(node.rotation[i], file, place + ".rotation");
            len += trs.rotation[i] * trs.rotation[i];
        }
        if (!(len > 0)) throw InputError(file, place + ".rotation", "the quaternion is zero");
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3) throw InputError(file, place + ".scale", "expected 3 numbers");
        for (int i = 0; i < 3; ++i) trs.scale[i] = checkedNumber(node.scale[i], file, place + ".scale");
    }
    return trs;
}

Mat4d composeLocalTransform(const NodeTrs& trs) {
    if (trs.hasMatrix) return trs.matrix;
    // glTF stores the unit quaternion as (x, y, z, w); rasterpipe's convention is [s, v].
    double x = trs.rotation[0], y = trs.rotation[1], z = trs.rotation[2], w = trs.rotation[3];
    double len = std::sqrt(x * x + y * y + z * z + w * w);
    if (len > 0) x /= len, y /= len, z /= len, w /= len;
    Mat3d q = Mat3d::fromRows({1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                              {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                              {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)});
    return translate(trs.translation) * Mat4d::fromMat3(q) * scale(trs.scale);
}

Mat4d rigidPart(const Mat4d& m) {
    Vec3d x = normalize(m.column(0).xyz());
    Vec3d y = m.column(1).xyz();
    y = normalize(y - x * dot(x, y));
    Vec3d z = cross(x, y);
    Mat4d r = Mat4d::identity();
    for (int i = 0; i < 3; ++i) {
        r.m[i][0] = x[i];
        r.m[i][1] = y[i];
        r.m[i][2] = z[i];
        r.m[i][3] = m.m[i][3];
    }
    return r;
}

}  // namespace rasterpipe::gltf
