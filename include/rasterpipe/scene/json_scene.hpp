// The JSON scene format (docs/scene-format.md, docs/scene.schema.json).
//
// Implements: image size and samples, background, handedness (a left-handed scene is
// mirrored through z on load and renders as its right-handed twin), units (glTF models, in
// metres, are scaled into scene units), camera by look-at or orientation with perspective or
// orthographic projection, lights, objects from built-in primitives or included glTF files
// with T·R·S transforms or a matrix, orientations in every representation of
// orientation/spec.hpp plus "look-at", flat colours and materials. Every error names the
// file and the key path (an included glTF's errors name its element too); JSON syntax errors
// name the line and column.
// Does not implement: using an included glTF file's cameras (the JSON camera is the camera).
#pragma once

#include <filesystem>
#include <string>

#include <rasterpipe/io/input_policy.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

// Reads and parses `path`. Throws InputError (file missing or unreadable, invalid JSON,
// unknown keys, wrong types, impossible values, an included glTF file outside the scene's
// folder or over the memory limit: `input`, docs/reliability.md).
Scene loadJsonScene(const std::filesystem::path& path, const InputPolicy& input = {});

// Parses scene text; `fileName` is used in messages and to resolve relative paths.
Scene parseJsonScene(const std::string& text, const std::string& fileName, const InputPolicy& input = {});

// Reads a whole file; throws InputError naming it when it is missing or unreadable, or when
// it (and its parse tree) would not fit `input`'s memory budget.
std::string readTextFile(const std::filesystem::path& path, const InputPolicy& input = {});

}  // namespace rasterpipe
