#include <rasterpipe/io/interrupt.hpp>

#include <atomic>
#include <climits>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace rasterpipe {

namespace {

// One registered temporary file. `state` says whether `path` may be read by the handler:
// the writer claims a free slot, copies the path, then publishes it (release); the handler
// reads only published slots (acquire). Only atomics and a fixed buffer: the handler may
// run at any instruction of any thread, and may call nothing but async-signal-safe functions
// (POSIX.1-2017 §2.4.3: unlink, write, _exit, sigaction among them).
struct RegistrySlot {
    enum State : int { kFree = 0, kClaimed = 1, kPublished = 2 };
    std::atomic<int> state{kFree};
    char path[PATH_MAX];
};
static_assert(std::atomic<int>::is_always_lock_free, "the interrupt handler needs lock-free atomics");

RegistrySlot registry[kMaxRegisteredTemporaryFiles];

constexpr int kHandledSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kHandledSignalCount = sizeof kHandledSignals / sizeof kHandledSignals[0];

// What each signal did before this copy of the code installed its handler. The OpenImageIO
// module carries its own copy of this file (and of its registry): its handler removes its
// files, then calls the executable's (joinInstalledInterruptHandlers).
struct sigaction previous[kHandledSignalCount];
bool installed = false;

void writeMessage(const char* text) {
    ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
    (void)ignored;
}

const char* signalName(int signal) {
    switch (signal) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        default: return "SIGHUP";
    }
}

void removeRegisteredFiles() {
    for (RegistrySlot& slot : registry)
        if (slot.state.load(std::memory_order_acquire) == RegistrySlot::kPublished) ::unlink(slot.path);
}

void onInterrupt(int signal) {
    removeRegisteredFiles();
    for (int i = 0; i < kHandledSignalCount; ++i) {
        if (kHandledSignals[i] != signal) continue;
        const struct sigaction& before = previous[i];
        bool chained = !(before.sa_flags & SA_SIGINFO) && before.sa_handler != SIG_DFL && before.sa_handler != SIG_IGN;
        if (chained) {
            before.sa_handler(signal);  // the other copy's handler: its files, then _exit
            return;
        }
    }
    writeMessage("rasterpipe: interrupted by ");
    writeMessage(signalName(signal));
    writeMessage("; no partial output file left\n");
    ::_exit(exitCodeForSignal(signal));
}

void install() {
    if (installed) return;
    installed = true;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    // While one handler runs, the others wait: it ends the process anyway.
    for (int signal : kHandledSignals) sigaddset(&action.sa_mask, signal);
    for (int i = 0; i < kHandledSignalCount; ++i) {
        // A signal ignored when the process started (nohup; SIGINT for a background job of a
        // non-interactive shell) stays ignored, as the shell's user asked.
        if (sigaction(kHandledSignals[i], nullptr, &previous[i]) != 0 || previous[i].sa_handler == SIG_IGN) continue;
        sigaction(kHandledSignals[i], &action, nullptr);
    }
}

}  // namespace

void installInterruptHandlers() {
    install();
    std::signal(SIGXFSZ, SIG_IGN);
}

void joinInstalledInterruptHandlers() {
    struct sigaction current {};
    if (sigaction(SIGINT, nullptr, &current) != 0) return;
    if (current.sa_handler == SIG_DFL || current.sa_handler == SIG_IGN || current.sa_handler == onInterrupt) return;
    install();
}

TemporaryFileRegistration::TemporaryFileRegistration(const std::filesystem::path& temporary) {
    const std::string& text = temporary.native();
    if (text.size() >= PATH_MAX) return;
    for (int i = 0; i < kMaxRegisteredTemporaryFiles; ++i) {
        int expected = RegistrySlot::kFree;
        if (!registry[i].state.compare_exchange_strong(expected, RegistrySlot::kClaimed, std::memory_order_acquire))
            continue;
        std::memcpy(registry[i].path, text.c_str(), text.size() + 1);
        registry[i].state.store(RegistrySlot::kPublished, std::memory_order_release);
        slot_ = i;
        return;
    }
}

TemporaryFileRegistration::~TemporaryFileRegistration() {
    if (slot_ >= 0) registry[slot_].state.store(RegistrySlot::kFree, std::memory_order_release);
}

}  // namespace rasterpipe
