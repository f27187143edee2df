#include <rasterpipe/io/atomic_output.hpp>

#include <fstream>
#include <random>
#include <system_error>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

namespace {

// The temporary lives beside the destination (same file system, so rename is atomic) and
// keeps the destination's extension, because OpenImageIO picks the format from it.
std::filesystem::path temporaryPathFor(const std::filesystem::path& destination) {
    std::random_device device;
    std::string stem = destination.stem().string();
    std::string tag = std::to_string(device() % 1000000u);
    return destination.parent_path() / ("." + stem + ".tmp" + tag + destination.extension().string());
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& destination,
                         const std::function<void(const std::filesystem::path&)>& writeTo) {
    std::filesystem::path parent = destination.parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) {
        throw InputError(destination.string(), "", "the output directory does not exist");
    }
    std::filesystem::path temporary = temporaryPathFor(destination);
    try {
        writeTo(temporary);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw;
    }
    std::error_code error;
    std::filesystem::rename(temporary, destination, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw InputError(destination.string(), "", "cannot write the output file: " + error.message());
    }
}

void writeTextFileAtomically(const std::filesystem::path& destination, const std::string& content) {
    writeFileAtomically(destination, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary);
        out << content;
        out.close();
        if (!out) throw InputError(destination.string(), "", "cannot write the output file");
    });
}

}  // namespace rasterpipe
