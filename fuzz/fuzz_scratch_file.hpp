// A scratch file for fuzz targets whose code under test reads files by name (the glTF
// loader, the comparison reader): the bytes are written to a private directory, made once
// per process under /dev/shm (memory, fast) or $TMPDIR, and removed when the process exits.
//
// Implements: the directory and writing one named file in it.
// Does not implement: cleanup after a crash (libFuzzer leaves through _exit or a signal; the
// directory is then left behind, named rasterpipe-fuzz-XXXXXX).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace rasterpipe::fuzz {

inline const std::filesystem::path& scratchDirectory() {
    static const std::filesystem::path directory = [] {
        std::error_code error;
        std::filesystem::path base = std::filesystem::is_directory("/dev/shm", error)
                                         ? std::filesystem::path("/dev/shm")
                                         : std::filesystem::temp_directory_path();
        std::string pattern = (base / "rasterpipe-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) {
            std::perror("fuzz: cannot make a scratch directory");
            std::abort();
        }
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(scratchDirectory(), ignored);
        });
        return std::filesystem::path(pattern);
    }();
    return directory;
}

// Writes `size` bytes to scratchDirectory()/name and returns its path.
inline std::filesystem::path writeScratchFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
    std::filesystem::path path = scratchDirectory() / name;
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file || (size > 0 && std::fwrite(data, 1, size, file) != size) || std::fclose(file) != 0) {
        std::perror("fuzz: cannot write a scratch file");
        std::abort();
    }
    return path;
}

}  // namespace rasterpipe::fuzz
