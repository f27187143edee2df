// Reading glTF 2.0 accessors (§3.6.2 "Accessors", §3.6.2.3 "Sparse accessors",
// §3.11 "normalized" integer mapping) into doubles, and index accessors into 32-bit unsigned
// integers (a third of the memory of doubles: a 1 M-triangle mesh has 3 M indices), with
// every bound checked first.
//
// Implements: all seven component types (BYTE … FLOAT, the spec's six plus nothing else),
// normalized integers, interleaved buffer views (byteStride), accessors without a buffer view
// (zeros), sparse substitution, and the checks that keep every read inside its buffer:
// accessor and view ranges, strides, alignment, sparse index order and range, absurd counts,
// and the memory the values take (checked against the budget before they are allocated).
// Non-finite floats are returned as they are: the mesh reader drops the vertices that hold them.
// MAT4 reads as 16 components, column-major (skins' inverseBindMatrices).
// Does not implement: MAT2/MAT3 accessors (their columns are padded; nothing uses them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <rasterpipe/io/input_policy.hpp>

namespace tinygltf {
class Model;
}

namespace rasterpipe::gltf {

// More elements than this in one accessor is treated as an absurd count, not as a model:
// it bounds what an accessor without a buffer view (all zeros) can make us allocate.
inline constexpr std::size_t kMaxAccessorElements = std::size_t{1} << 26;

template <class Value>
struct BasicAccessorValues {
    int components = 1;             // 1 (SCALAR) … 4 (VEC4)
    std::size_t count = 0;          // elements
    int componentType = 0;          // TINYGLTF_COMPONENT_TYPE_*
    std::vector<Value> values;      // count × components, normalized where the accessor says so

    Value at(std::size_t element, int component) const { return values[element * components + component]; }
};
using AccessorValues = BasicAccessorValues<double>;
using IndexAccessorValues = BasicAccessorValues<std::uint32_t>;

// Reads accessors[index]. `file` and `usedBy` (e.g. "meshes[2].primitives[0].attributes.POSITION")
// name the place in InputError messages. Throws InputError for anything out of range.
AccessorValues readAccessor(const tinygltf::Model& model, int index, const std::string& file,
                            const std::string& usedBy, const InputPolicy& input = {});

// The same for a primitive's indices (§3.7.2.1): throws InputError, naming `usedBy`, unless
// the accessor is SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, whose values 32-bit
// unsigned integers hold exactly.
IndexAccessorValues readIndexAccessor(const tinygltf::Model& model, int index, const std::string& file,
                                      const std::string& usedBy, const InputPolicy& input = {});

// The number of components of a TINYGLTF_TYPE_* (1 … 4, 16 for MAT4; 0 for MAT2, MAT3 and
// unknown types).
int componentsOfType(int type);

}  // namespace rasterpipe::gltf
