// What a loader may do on behalf of one command (docs/reliability.md): which files a scene
// file may name (io/file_confinement.hpp) and how much memory its contents may take
// (io/memory_budget.hpp). Every command that loads scenes fills one from --allow-outside and
// --max-memory (and --max-input-size) and hands it down to the JSON scene and glTF loaders.
// Does not implement: limits that do not depend on the command line (image and texture
// dimensions, JSON nesting, element counts): those are fixed, next to what they bound.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <rasterpipe/io/file_confinement.hpp>
#include <rasterpipe/io/memory_budget.hpp>

namespace rasterpipe {

struct InputPolicy {
    FileConfinement confinement;
    // The command's budget; null (library callers, tests) checks only the fixed limits.
    MemoryBudget* memory = nullptr;
    // --max-input-size: the largest scene file (the one a command names, not the files it
    // refers to) loadSceneFile accepts, in bytes; none when unset.
    std::optional<std::uint64_t> maxInputFileBytes;

    void requireMemory(std::uint64_t bytes, const std::string& what, const std::string& file, const std::string& place) const {
        if (memory) memory->require(bytes, what, file, place);
    }
    void chargeMemory(std::uint64_t bytes, const std::string& what, const std::string& file, const std::string& place) const {
        if (memory) memory->charge(bytes, what, file, place);
    }
};

}  // namespace rasterpipe
