#include <rasterpipe/io/atomic_output.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/interrupt.hpp>

namespace rasterpipe {

namespace {

// Names tried before giving up when every one is taken (another writer's temporary, or a
// stale one left by SIGKILL): with a million names, ten collisions in a row mean something
// other than chance.
constexpr int kTemporaryNameAttempts = 10;

// The temporary lives beside the destination (same file system, so rename is atomic) and
// keeps the destination's extension, because OpenImageIO picks the format from it.
std::filesystem::path temporaryPathFor(const std::filesystem::path& destination, std::random_device& device) {
    std::string stem = destination.stem().string();
    std::string tag = std::to_string(device() % 1000000u);
    return destination.parent_path() / ("." + stem + ".tmp" + tag + destination.extension().string());
}

[[noreturn]] void cannotWrite(const std::filesystem::path& destination, const std::string& why) {
    throw InputError(destination.string(), "", "cannot write the output file: " + why);
}

// Flushes the file's data to the disk, so that after a system crash the renamed file is the
// complete new one or the old one, never an empty or truncated file under the new name
// (rename orders nothing by itself: ext4 data=writeback, XFS). Errors of delayed allocation
// (a full disk, EIO) show up here too, when the writer's own close did not see them.
void flushToDisk(const std::filesystem::path& temporary, const std::filesystem::path& destination) {
    int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) cannotWrite(destination, std::strerror(errno));
    int result = ::fsync(fd);
    int error = errno;
    ::close(fd);
    if (result != 0 && error != EINVAL) cannotWrite(destination, std::strerror(error));  // EINVAL: no fsync here (a pipe)
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& destination,
                         const std::function<void(const std::filesystem::path&)>& writeTo) {
    std::filesystem::path parent = destination.parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) {
        throw InputError(destination.string(), "", "the output directory does not exist");
    }
    // Created here, exclusively, so that an existing file (or a symlink planted under the
    // name) is never written through; registered first, so that an interrupt between
    // creating and registering cannot leave it behind (interrupt.hpp).
    std::random_device device;
    std::filesystem::path temporary;
    std::optional<TemporaryFileRegistration> registration;
    for (int attempt = 0;; ++attempt) {
        temporary = temporaryPathFor(destination, device);
        registration.emplace(temporary);
        int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            break;
        }
        int error = errno;
        registration.reset();
        if (error != EEXIST || attempt + 1 == kTemporaryNameAttempts) cannotWrite(destination, std::strerror(error));
    }
    auto removeTemporary = [&] {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
    };
    try {
        writeTo(temporary);
        flushToDisk(temporary, destination);
    } catch (...) {
        removeTemporary();
        throw;
    }
    std::error_code error;
    std::filesystem::rename(temporary, destination, error);
    if (error) {
        removeTemporary();
        cannotWrite(destination, error.message());
    }
}

void writeBytesToFile(const std::filesystem::path& file, std::string_view bytes, const std::filesystem::path& destination) {
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (!out) cannotWrite(destination, std::strerror(errno));
    bool written = bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
    int writeError = errno;
    // A full disk may show up only at the flush in fclose.
    bool closed = std::fclose(out) == 0;
    if (!written) cannotWrite(destination, std::strerror(writeError));
    if (!closed) cannotWrite(destination, std::strerror(errno));
}

void writeTextFileAtomically(const std::filesystem::path& destination, const std::string& content) {
    writeFileAtomically(destination,
                        [&](const std::filesystem::path& temporary) { writeBytesToFile(temporary, content, destination); });
}

}  // namespace rasterpipe
