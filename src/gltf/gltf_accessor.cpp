#include "gltf_accessor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::gltf {

namespace {

int componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not glTF 2.0 accessor component types
    }
}

// One component at `p` (little-endian, as glTF requires), mapped to double; normalized
// integers by §3.11: max(c / (2^(b−1) − 1), −1) for signed, c / (2^b − 1) for unsigned.
double decodeComponent(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            std::int8_t c;
            std::memcpy(&c, p, 1);
            return normalized ? std::max(c / 127.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            std::uint8_t c;
            std::memcpy(&c, p, 1);
            return normalized ? c / 255.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t c;
            std::memcpy(&c, p, 2);
            return normalized ? std::max(c / 32767.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t c;
            std::memcpy(&c, p, 2);
            return normalized ? c / 65535.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t c;
            std::memcpy(&c, p, 4);
            return c;
        }
        default: {
            float c;
            std::memcpy(&c, p, 4);
            return c;
        }
    }
}

// A checked window into a buffer: `bufferViews[view]` restricted to what it declares.
struct ViewBytes {
    const unsigned char* data = nullptr;
    std::size_t length = 0;
    std::size_t stride = 0;  // 0: tightly packed
};

ViewBytes checkedView(const tinygltf::Model& model, int view, const std::string& file, const std::string& place) {
    if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size()) {
        throw InputError(file, place, "bufferView " + std::to_string(view) + " does not exist (the file has " +
                                          std::to_string(model.bufferViews.size()) + ")");
    }
    const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(view)];
    std::string viewPlace = place + ": bufferViews[" + std::to_string(view) + "]";
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size()) {
        throw InputError(file, viewPlace, "buffer " + std::to_string(bv.buffer) + " does not exist");
    }
    const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(bv.buffer)];
    if (bv.byteOffset > buffer.data.size() || bv.byteLength > buffer.data.size() - bv.byteOffset) {
        throw InputError(file, viewPlace,
                         "bytes " + std::to_string(bv.byteOffset) + " + " + std::to_string(bv.byteLength) +
                             " lie outside buffers[" + std::to_string(bv.buffer) + "] (" +
                             std::to_string(buffer.data.size()) + " bytes)");
    }
    if (bv.byteStride != 0 && (bv.byteStride < 4 || bv.byteStride > 252 || bv.byteStride % 4 != 0)) {
        throw InputError(file, viewPlace, "byteStride must be a multiple of 4 from 4 to 252, got " +
                                              std::to_string(bv.byteStride));
    }
    return {buffer.data.data() + bv.byteOffset, bv.byteLength, bv.byteStride};
}

// Checks that `count` elements of `elementSize` bytes at `offset` with `stride` fit `view`.
void checkRange(const ViewBytes& view, std::size_t offset, std::size_t stride, std::size_t elementSize,
                std::size_t count, const std::string& file, const std::string& place) {
    if (count == 0) return;
    bool fits = offset <= view.length && elementSize <= view.length - offset &&
                (count - 1) <= (view.length - offset - elementSize) / stride;
    if (!fits) {
        throw InputError(file, place,
                         std::to_string(count) + " elements of " + std::to_string(elementSize) + " bytes (stride " +
                             std::to_string(stride) + ") from byte " + std::to_string(offset) +
                             " do not fit in the buffer view's " + std::to_string(view.length) + " bytes");
    }
}

}  // namespace

int componentsOfType(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT4: return 16;  // inverseBindMatrices (§3.7.3.1), column-major
        default: return 0;
    }
}

namespace {

bool isUnsignedIntegerType(int componentType) {
    return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

// readAccessor and readIndexAccessor: the same checks, one storage type each. Value is double
// or, for index accessors only (checked below), std::uint32_t.
template <class Value>
BasicAccessorValues<Value> readAccessorAs(const tinygltf::Model& model, int index, const std::string& file,
                                          const std::string& usedBy, const InputPolicy& input) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        throw InputError(file, usedBy, "accessor " + std::to_string(index) + " does not exist (the file has " +
                                           std::to_string(model.accessors.size()) + ")");
    }
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    // The place names the user of the accessor too: "meshes[0].primitives[0].attributes.POSITION: accessors[3]".
    const std::string place = usedBy + ": accessors[" + std::to_string(index) + "]";
    BasicAccessorValues<Value> out;
    out.components = componentsOfType(a.type);
    out.componentType = a.componentType;
    if (out.components == 0) throw InputError(file, place, "matrix accessors are not supported here");
    const int size = componentSize(a.componentType);
    if (size == 0) throw InputError(file, place, "componentType " + std::to_string(a.componentType) + " is not a glTF 2.0 component type");
    if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
        throw InputError(file, place, "normalized must not be set for FLOAT or UNSIGNED_INT components (§3.6.2.2)");
    }
    if (a.count == 0) throw InputError(file, place, "count must be at least 1");
    if (a.count > kMaxAccessorElements) {
        throw InputError(file, place, "count " + std::to_string(a.count) + " is absurd (more than " +
                                          std::to_string(kMaxAccessorElements) + " elements)");
    }
    out.count = a.count;
    if constexpr (std::is_integral_v<Value>) {
        if (out.components != 1 || !isUnsignedIntegerType(a.componentType)) {
            throw InputError(file, usedBy, "indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        }
    }
    const std::size_t elementSize = static_cast<std::size_t>(size) * static_cast<std::size_t>(out.components);
    const std::size_t valueCount = out.count * static_cast<std::size_t>(out.components);
    // Checked before anything is allocated: an accessor without a buffer view may claim
    // gigabytes of zeros in a few bytes of JSON.
    input.requireMemory(multiplyBytes(valueCount, sizeof(Value)),
                        "reading " + std::to_string(out.count) + " elements of " + std::to_string(out.components) +
                            (out.components == 1 ? " value" : " values"),
                        file, place);

    if (a.bufferView >= 0) {
        ViewBytes view = checkedView(model, a.bufferView, file, place);
        std::size_t stride = view.stride != 0 ? view.stride : elementSize;
        if (stride < elementSize) {
            throw InputError(file, place, "the buffer view's byteStride " + std::to_string(stride) +
                                              " is smaller than one element (" + std::to_string(elementSize) + " bytes)");
        }
        if (a.byteOffset % static_cast<std::size_t>(size) != 0) {
            throw InputError(file, place, "byteOffset " + std::to_string(a.byteOffset) +
                                              " is not a multiple of the component size (§3.6.2.4)");
        }
        checkRange(view, a.byteOffset, stride, elementSize, out.count, file, place);
        // Appended rather than written over a zero-filled vector: for the 1 M-triangle sphere
        // the zero fill was a tenth of the load time (docs/performance.md).
        out.values.reserve(valueCount);
        for (std::size_t i = 0; i < out.count; ++i) {
            const unsigned char* element = view.data + a.byteOffset + i * stride;
            for (int c = 0; c < out.components; ++c)
                out.values.push_back(static_cast<Value>(decodeComponent(element + c * size, a.componentType, a.normalized)));
        }
    } else {
        // §3.6.2.3: without a buffer view the accessor is all zeros (useful only with sparse).
        out.values.assign(valueCount, Value{0});
    }

    if (a.sparse.isSparse) {
        const std::string sparsePlace = place + ".sparse";
        if (a.sparse.count < 1 || static_cast<std::size_t>(a.sparse.count) > out.count) {
            throw InputError(file, sparsePlace, "count must be from 1 to the accessor's count " +
                                                    std::to_string(out.count) + ", got " + std::to_string(a.sparse.count));
        }
        const std::size_t n = static_cast<std::size_t>(a.sparse.count);
        int indexType = a.sparse.indices.componentType;
        if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            throw InputError(file, sparsePlace + ".indices", "componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        }
        if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) {
            throw InputError(file, sparsePlace, "byteOffset must not be negative");
        }
        const std::size_t indexSize = static_cast<std::size_t>(componentSize(indexType));
        ViewBytes indexView = checkedView(model, a.sparse.indices.bufferView, file, sparsePlace + ".indices");
        ViewBytes valueView = checkedView(model, a.sparse.values.bufferView, file, sparsePlace + ".values");
        const std::size_t indexOffset = static_cast<std::size_t>(a.sparse.indices.byteOffset);
        const std::size_t valueOffset = static_cast<std::size_t>(a.sparse.values.byteOffset);
        checkRange(indexView, indexOffset, indexSize, indexSize, n, file, sparsePlace + ".indices");
        checkRange(valueView, valueOffset, elementSize, elementSize, n, file, sparsePlace + ".values");
        double previous = -1;
        for (std::size_t k = 0; k < n; ++k) {
            double target = decodeComponent(indexView.data + indexOffset + k * indexSize, indexType, false);
            if (target >= static_cast<double>(out.count)) {
                throw InputError(file, sparsePlace + ".indices", "index " + std::to_string(static_cast<long long>(target)) +
                                                                     " is beyond the accessor's count " + std::to_string(out.count));
            }
            if (target <= previous) {
                throw InputError(file, sparsePlace + ".indices", "indices must strictly increase (§3.6.2.3)");
            }
            previous = target;
            const std::size_t element = static_cast<std::size_t>(target);
            const unsigned char* source = valueView.data + valueOffset + k * elementSize;
            for (int c = 0; c < out.components; ++c)
                out.values[element * out.components + c] =
                    static_cast<Value>(decodeComponent(source + c * size, a.componentType, a.normalized));
        }
    }

    return out;
}

}  // namespace

AccessorValues readAccessor(const tinygltf::Model& model, int index, const std::string& file, const std::string& usedBy,
                            const InputPolicy& input) {
    return readAccessorAs<double>(model, index, file, usedBy, input);
}

IndexAccessorValues readIndexAccessor(const tinygltf::Model& model, int index, const std::string& file,
                                      const std::string& usedBy, const InputPolicy& input) {
    return readAccessorAs<std::uint32_t>(model, index, file, usedBy, input);
}

}  // namespace rasterpipe::gltf
