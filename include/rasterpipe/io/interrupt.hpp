// Stopping cleanly on SIGINT and SIGTERM (and SIGHUP): no output is ever left half-written.
//
// Every output file is written to a temporary file beside it and renamed over it whole
// (atomic_output.hpp), so a finished output is complete and an existing one is untouched
// until the rename. What an interrupt could leave behind is the temporary file of the
// output in flight. writeFileAtomically registers each temporary file here for as long as
// it exists, and the handler installed by installInterruptHandlers removes the registered
// ones, says so on stderr and exits at once with 128 + the signal's number (130 for SIGINT,
// 143 for SIGTERM, 129 for SIGHUP), as shells report a process a signal stopped.
//
// Why exit at once rather than set a flag and finish the frame in flight: nothing of a frame
// is on disk until its temporary file is written, so there is nothing to finish; a render
// of a large image can take minutes, and Ctrl-C should not wait for it. A command that
// writes many files (stages, compare --dir, animate) needs nothing more than to write each
// one with writeFileAtomically: the files done stay, complete; the one in flight goes.
//
// A writer that makes a temporary file some other way registers it with
// TemporaryFileRegistration, before it creates the file (a signal between creating and
// registering would leave it behind) and for as long as the file exists.
//
// installInterruptHandlers also ignores SIGXFSZ, so that a file-size limit (RLIMIT_FSIZE,
// `ulimit -f`) makes a write fail with EFBIG, which the writers report as an error like a
// full disk (exit 2, temporary file removed), instead of killing the process mid-write.
//
// Implements: the handlers, the registry (a fixed table, async-signal-safe to walk).
// Does not implement: cleanup after SIGKILL or a crash (nothing can run then; a stale
// `.NAME.tmpNNNNNN.EXT` file may remain, never the destination half-written); stopping
// between frames with a summary (a command that wants it can check nothing: it is gone).
#pragma once

#include <filesystem>

namespace rasterpipe {

// The exit status after `signal`: 128 + its number.
constexpr int exitCodeForSignal(int signal) { return 128 + signal; }

// Installs the handlers for SIGINT, SIGTERM and SIGHUP, and ignores SIGXFSZ. Once, early in
// main(); calling it again changes nothing. A signal that is ignored when it is called (nohup;
// SIGINT for a background job of a non-interactive shell) stays ignored.
void installInterruptHandlers();

// For a copy of this code in a dlopen'ed module (the OpenImageIO module links its own
// rasterpipe_io, with its own registry, src/oiio/oiio_module_entry.cpp): if the process has
// installed the handlers, adds this copy's, which removes this copy's registered files and
// then calls the handler it replaced. Does nothing otherwise, or when called again.
void joinInstalledInterruptHandlers();

// Registers `temporary` for removal by the interrupt handler while this object lives. Paths
// longer than PATH_MAX, or more than kMaxRegisteredTemporaryFiles at once, are not
// registered (the write still happens; only the clean-up on interrupt is lost).
class TemporaryFileRegistration {
public:
    explicit TemporaryFileRegistration(const std::filesystem::path& temporary);
    ~TemporaryFileRegistration();
    TemporaryFileRegistration(const TemporaryFileRegistration&) = delete;
    TemporaryFileRegistration& operator=(const TemporaryFileRegistration&) = delete;

    bool registered() const { return slot_ >= 0; }

private:
    int slot_ = -1;
};

// Temporary files that can be registered at the same time (one per thread writing is plenty).
inline constexpr int kMaxRegisteredTemporaryFiles = 64;

}  // namespace rasterpipe
