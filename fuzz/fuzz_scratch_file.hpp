// A scratch file for fuzz targets whose code under test reads files by name (the glTF
// loader, the comparison reader): the bytes are written to a private directory, made once
// per process under $RASTERPIPE_FUZZ_SCRATCH (tools/fuzz sets it, and removes it after the
// run), else /dev/shm (memory, fast) or the temporary directory, and removed at exit.
//
// Implements: the directory and writing one named file in it.
// Does not implement: cleanup when libFuzzer leaves through _Exit (at -max_total_time, on a
// crash): the directory, rasterpipe-fuzz-XXXXXX, is then left behind, hence tools/fuzz's own.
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
        const char* chosen = std::getenv("RASTERPIPE_FUZZ_SCRATCH");
        std::filesystem::path base = chosen && *chosen ? std::filesystem::path(chosen)
                                     : std::filesystem::is_directory("/dev/shm", error)
                                         ? std::filesystem::path("/dev/shm")
                                         : std::filesystem::temp_directory_path();
        std::string pattern = (base / "rasterpipe-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) {
            std::perror("fuzz: cannot make a scratch directory");
            std::abort();
        }
        return std::filesystem::path(pattern);
    }();
    // Registered once `directory` is made, so that at exit it runs before `directory` is
    // destroyed (exit runs atexit functions and static destructors in reverse order).
    static const bool removedAtExit = std::atexit([] {
        std::error_code ignored;
        std::filesystem::remove_all(scratchDirectory(), ignored);
    }) == 0;
    (void)removedAtExit;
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
