// Writing images when the disk fills up (docs/reliability.md, "Nothing lost"): every image
// writer — libpng's PNG writer and OpenImageIO's for every other format — must report the
// failed write (InputError naming the file) and leave no partial file, never a truncated file
// renamed into place. A full disk is simulated by a file-size limit (RLIMIT_FSIZE: writes
// beyond it fail with EFBIG), with SIGXFSZ ignored as the CLI ignores it.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include <rasterpipe/image/png_writer.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/oiio/oiio_image_writer.hpp>

using namespace rasterpipe;
namespace fs = std::filesystem;

namespace {

// 64×64 RGB noise: it does not compress below the limit in any format.
Srgb8Image noise() {
    Srgb8Image image;
    image.width = image.height = 64;
    image.channels = 3;
    std::uint32_t state = 12345;
    for (int i = 0; i < 64 * 64 * 3; ++i) {
        state = state * 1664525u + 1013904223u;
        image.bytes.push_back(static_cast<std::uint8_t>(state >> 24));
    }
    return image;
}

constexpr rlim_t kLimit = 2000;  // bytes; each format's file of noise() is larger (checked below)

// Writes `path` with the soft file-size limit lowered to kLimit (and SIGXFSZ ignored, as the
// CLI ignores it), then restores both. In this process, not a forked child: OpenImageIO's
// thread pool makes fork unsafe (a child can deadlock on a lock a pool thread held).
// Returns 2 for an InputError naming the file, 1 for no error, 3 for another message.
int writeUnderTheLimit(const fs::path& path, bool withOiio) {
    rlimit saved{};
    getrlimit(RLIMIT_FSIZE, &saved);
    rlimit limited = saved;
    limited.rlim_cur = kLimit;
    auto previous = std::signal(SIGXFSZ, SIG_IGN);
    setrlimit(RLIMIT_FSIZE, &limited);
    int outcome = 1;
    try {
        if (withOiio) writeSrgb8ImageWithOiio(path, noise());
        else writeSrgb8Png(path, noise());
    } catch (const InputError& error) {
        outcome = std::string(error.what()).find(path.filename().string()) != std::string::npos ? 2 : 3;
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    return outcome;
}

}  // namespace

TEST(ImageWriteFailures, AFullDiskIsReportedAndLeavesNoFile) {
    fs::path dir = fs::temp_directory_path() / ("rasterpipe-write-failures-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    struct Case {
        const char* name;
        bool withOiio;
    };
    for (Case c : {Case{"libpng.png", false}, Case{"oiio.png", true}, Case{"oiio.tif", true}, Case{"oiio.exr", true},
                   Case{"oiio.jpg", true}, Case{"oiio.bmp", true}, Case{"oiio.tga", true}}) {
        // Unlimited, it writes a file larger than the limit.
        fs::path free = dir / (std::string("free-") + c.name);
        if (c.withOiio) writeSrgb8ImageWithOiio(free, noise());
        else writeSrgb8Png(free, noise());
        ASSERT_GT(fs::file_size(free), kLimit) << c.name;
        fs::path limited = dir / (std::string("limited-") + c.name);
        EXPECT_EQ(writeUnderTheLimit(limited, c.withOiio), 2) << c.name;
        EXPECT_FALSE(fs::exists(limited)) << c.name;
        for (const auto& entry : fs::directory_iterator(dir))
            EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    }
    fs::remove_all(dir);
}
