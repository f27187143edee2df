// Writing an output file so that a failure never leaves a partial file and never destroys
// an existing one: the content goes to a temporary file in the same directory, which is
// renamed over the destination only once it is complete (rename(2) is atomic on POSIX).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace rasterpipe {

// Calls `writeTo(temporaryPath)`; if it returns normally, renames the temporary file to
// `destination`. If it throws, the temporary file is removed and the exception propagates;
// `destination` is untouched either way until the rename.
void writeFileAtomically(const std::filesystem::path& destination,
                         const std::function<void(const std::filesystem::path& temporaryPath)>& writeTo);

// Convenience for text and byte content.
void writeTextFileAtomically(const std::filesystem::path& destination, const std::string& content);

}  // namespace rasterpipe
