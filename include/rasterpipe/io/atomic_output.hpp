// Writing an output file so that a failure never leaves a partial file and never destroys
// an existing one: the content goes to a temporary file in the same directory, which is
// renamed over the destination only once it is complete (rename(2) is atomic on POSIX).
//
// The temporary file, `.STEM.tmpNNNNNN.EXT` beside the destination, is created exclusively
// (O_EXCL: never an existing file or a planted symlink), registered with the interrupt
// handler (interrupt.hpp: SIGINT or SIGTERM removes it), and flushed to the disk (fsync)
// before the rename, so that even after a system crash the destination is the old file or
// the complete new one. A full disk, a file-size limit or any other write error is an
// InputError naming the destination; the temporary file is then removed.
// Does not implement: fsync of the directory (after a system crash the rename itself may be
// lost, leaving the old file, which is complete), cleanup after SIGKILL.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace rasterpipe {

// Calls `writeTo(temporaryPath)`, which writes the whole content to that (existing, empty)
// file and throws on any error; if it returns normally, renames the temporary file to
// `destination`. If it throws, the temporary file is removed and the exception propagates;
// `destination` is untouched either way until the rename.
void writeFileAtomically(const std::filesystem::path& destination,
                         const std::function<void(const std::filesystem::path& temporaryPath)>& writeTo);

// Convenience for text and byte content.
void writeTextFileAtomically(const std::filesystem::path& destination, const std::string& content);

// Writes `bytes` to `file` (a temporary file a writeTo function was given), checking every
// write and the close; errors throw InputError naming `destination`. For writers that encode
// into memory first, because the library they encode with does not report a failed write
// (OpenImageIO's writers do not: src/oiio/oiio_image_writer.cpp).
void writeBytesToFile(const std::filesystem::path& file, std::string_view bytes, const std::filesystem::path& destination);

}  // namespace rasterpipe
