// The interrupt handlers (io/interrupt.hpp), each case in a child process (fork) that
// receives a real signal: exit status 128 + the signal, registered temporary files removed,
// other files kept, an inherited SIG_IGN respected, SIGXFSZ ignored.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/interrupt.hpp>

using namespace rasterpipe;
namespace fs = std::filesystem;

namespace {

// Runs `body` in a child process and returns its wait status.
int inChild(const std::function<void()>& body) {
    std::fflush(nullptr);
    pid_t pid = fork();
    if (pid == 0) {
        body();
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

fs::path scratchFolder(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("rasterpipe-interrupt-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void touch(const fs::path& path) { std::ofstream(path) << "x"; }

}  // namespace

TEST(Interrupt, ExitCodesAreShellConventions) {
    EXPECT_EQ(exitCodeForSignal(SIGINT), 130);
    EXPECT_EQ(exitCodeForSignal(SIGTERM), 143);
    EXPECT_EQ(exitCodeForSignal(SIGHUP), 129);
}

TEST(Interrupt, SignalRemovesRegisteredFilesAndExitsWith128PlusTheSignal) {
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
        fs::path dir = scratchFolder("signal");
        fs::path registered = dir / ".out.tmp123.png", other = dir / "kept.png", released = dir / "released.png";
        int status = inChild([&] {
            installInterruptHandlers();
            { TemporaryFileRegistration done(released); touch(released); }  // registration over: kept
            TemporaryFileRegistration registration(registered);
            touch(registered);
            touch(other);
            if (!registration.registered()) _exit(99);
            raise(signal);
            _exit(98);  // not reached
        });
        ASSERT_TRUE(WIFEXITED(status)) << "signal " << signal;
        EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
        EXPECT_FALSE(fs::exists(registered)) << "signal " << signal;
        EXPECT_TRUE(fs::exists(other));
        EXPECT_TRUE(fs::exists(released));
        fs::remove_all(dir);
    }
}

TEST(Interrupt, ASignalIgnoredAtStartStaysIgnored) {
    int status = inChild([] {
        std::signal(SIGINT, SIG_IGN);
        installInterruptHandlers();
        raise(SIGINT);
        _exit(7);
    });
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 7);
}

TEST(Interrupt, AnInterruptDuringAnAtomicWriteRemovesItsTemporaryFile) {
    fs::path dir = scratchFolder("atomic");
    fs::path destination = dir / "picture.png";
    std::ofstream(destination) << "precious";
    int status = inChild([&] {
        installInterruptHandlers();
        writeFileAtomically(destination, [&](const fs::path& temporary) {
            std::ofstream(temporary) << "half a pic";
            raise(SIGTERM);
        });
        _exit(98);  // not reached
    });
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 143);
    std::ifstream in(destination);
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(content, "precious");
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(dir)) entries += entry.path() != destination;
    EXPECT_EQ(entries, 0) << "the temporary file was left behind";
    fs::remove_all(dir);
}

TEST(Interrupt, AFileSizeLimitIsAWriteErrorNotASignal) {
    fs::path dir = scratchFolder("fsize");
    fs::path destination = dir / "big.txt";
    int status = inChild([&] {
        installInterruptHandlers();
        rlimit limit{1000, 1000};
        setrlimit(RLIMIT_FSIZE, &limit);
        try {
            writeTextFileAtomically(destination, std::string(5000, 'x'));
        } catch (const std::exception& error) {
            _exit(std::string(error.what()).find("too large") != std::string::npos ? 2 : 3);
        }
        _exit(0);
    });
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_FALSE(fs::exists(destination));
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}
