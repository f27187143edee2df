// writeFileAtomically (io/atomic_output.hpp): the temporary file beside the destination, with
// its extension, created empty and exclusively; renamed only on success; removed on failure,
// with an existing destination untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>

using namespace rasterpipe;
namespace fs = std::filesystem;

namespace {

fs::path scratchFolder(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("rasterpipe-atomic-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string contentOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(AtomicOutput, TheTemporaryFileIsBesideTheDestinationEmptyWithItsExtension) {
    fs::path dir = scratchFolder("beside");
    fs::path seen;
    writeFileAtomically(dir / "image.tif", [&](const fs::path& temporary) {
        seen = temporary;
        EXPECT_TRUE(fs::is_regular_file(temporary));
        EXPECT_EQ(fs::file_size(temporary), 0u);
        std::ofstream(temporary) << "data";
    });
    EXPECT_EQ(seen.parent_path(), dir);
    EXPECT_EQ(seen.extension(), ".tif");
    EXPECT_EQ(seen.filename().string().rfind(".image.tmp", 0), 0u) << seen;
    EXPECT_FALSE(fs::exists(seen));
    EXPECT_EQ(contentOf(dir / "image.tif"), "data");
    fs::remove_all(dir);
}

TEST(AtomicOutput, AFailedWriteLeavesNothingAndKeepsTheOldFile) {
    fs::path dir = scratchFolder("failed");
    std::ofstream(dir / "old.png") << "precious";
    for (const char* name : {"old.png", "new.png"}) {
        EXPECT_THROW(writeFileAtomically(dir / name,
                                         [](const fs::path& temporary) {
                                             std::ofstream(temporary) << "half";
                                             throw std::runtime_error("disk on fire");
                                         }),
                     std::runtime_error);
    }
    EXPECT_EQ(contentOf(dir / "old.png"), "precious");
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(dir)) entries += entry.path().filename() != "old.png";
    EXPECT_EQ(entries, 0);
    fs::remove_all(dir);
}

TEST(AtomicOutput, TextFilesReplaceTheOldContentWhole) {
    fs::path dir = scratchFolder("text");
    writeTextFileAtomically(dir / "a.json", "first, longer content");
    writeTextFileAtomically(dir / "a.json", "second");
    EXPECT_EQ(contentOf(dir / "a.json"), "second");
    writeTextFileAtomically(dir / "empty.txt", "");
    EXPECT_EQ(fs::file_size(dir / "empty.txt"), 0u);
    fs::remove_all(dir);
}

TEST(AtomicOutput, AMissingFolderOrADirectoryInTheWayIsAnInputError) {
    fs::path dir = scratchFolder("errors");
    EXPECT_THROW(writeTextFileAtomically(dir / "no" / "such.txt", "x"), InputError);
    fs::create_directory(dir / "taken.txt");
    EXPECT_THROW(writeTextFileAtomically(dir / "taken.txt", "x"), InputError);
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(dir)) entries += entry.path().filename() != "taken.txt";
    EXPECT_EQ(entries, 0);
    fs::remove_all(dir);
}
