// `rasterpipe thumbnails DIR_OR_FILES… -o OUTDIR [--size 256] [--jobs N]`: a thumbnail of every
// glTF file found (thumbnail_inputs.hpp), all cores busy, continuing past broken files.
//
// Design: one process per file, `rasterpipe thumbnail IN OUT --size S` (this same executable,
// /proc/self/exe), N of them at once (--jobs, default one per hardware thread), each with
// --threads max(1, cores / N) and 1/N of the memory limit. Why processes and not oneTBB tasks
// in one process: a file that crashes the loader, or whose allocation fails, takes down only
// its own process and is reported as failed, while the batch goes on; each file has its own
// --max-memory budget (docs/reliability.md); and each picture is byte for byte what the
// desktop thumbnailer (the same command) makes. The cost, a process start-up per file, is a
// few milliseconds: the executable does not load OpenImageIO unless a file needs it
// (docs/performance.md, "Start-up").
//
// Each child's standard error is read through a pipe: on failure its last line is the
// reason in the summary; warnings of a file that succeeded are passed on. Progress: a bar on
// a terminal (stderr), one line per file otherwise. SIGINT/SIGTERM: no more files are
// started, the running ones are stopped (they remove their partial output) and the command
// exits 128 + signal.
//
// Does not implement: skipping pictures newer than their input, other output formats.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/memory_budget.hpp>
#include <rasterpipe/io/stop_request.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/raster/fixed_point.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "frame_timing.hpp"
#include "thumbnail_inputs.hpp"
#include "verbosity.hpp"

extern char** environ;

namespace rasterpipe::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kThumbnailsFooter = R"(Renders a thumbnail (exactly what 'rasterpipe thumbnail IN OUT --size S' makes) of every
.gltf and .glb found in each folder, recursively, and of each file named. Pictures mirror the
inputs' paths: DIR/a.glb -> OUTDIR/a.png, DIR/sub/b.gltf -> OUTDIR/sub/b.png (a.gltf beside
a.glb: a.gltf.png and a.glb.png). Files are
rendered in parallel, one process each (--jobs at once); a file that fails is reported and
the others go on. Progress: a bar on a terminal (stderr), one line per file otherwise; a
summary at the end (rendered, failed with the reason, time).

Examples:
  rasterpipe thumbnails scenes/ -o thumbs/
  rasterpipe thumbnails models/ extra.glb -o thumbs/ --size 128 --jobs 4

Exit codes: 0 every thumbnail written, 1 some failed (the others are written), 2 bad usage
(nothing rendered), 3 internal error, 130/143 stopped by SIGINT/SIGTERM)";

// A child's stderr kept for its reason: a failure's message is one line, warnings a few.
constexpr std::size_t kMaxKeptErrorBytes = 64 * 1024;

struct ThumbnailsOptions {
    std::vector<std::string> inputs;
    std::string outputFolder;
    int size = 256;
    std::optional<int> jobs;
    std::optional<std::uint64_t> maxMemory;
    std::vector<std::string> allowOutside;
    std::optional<std::string> maxInputSize;  // passed on as given
};

struct RunningChild {
    pid_t pid = -1;
    int errorPipe = -1;  // read end; -1 once at end of file
    std::size_t job = 0;
    std::string errors;
};

struct Failure {
    std::size_t job;
    std::string reason;
};

class Progress {
public:
    Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1) {}

    void fileDone(const ThumbnailJob& job, const std::string& failure) {
        ++done_;
        if (!failure.empty()) ++failed_;
        if (quiet_) return;
        if (!terminal_) {
            std::cerr << "rasterpipe thumbnails: (" << done_ << "/" << total_ << ") "
                      << (failure.empty() ? "written: " + job.output.string() : "failed: " + job.input.string() + ": " + failure)
                      << "\n";
            return;
        }
        constexpr int kBarWidth = 40;
        int filled = static_cast<int>(kBarWidth * done_ / std::max<std::size_t>(total_, 1));
        std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
                  << std::string(static_cast<std::size_t>(kBarWidth - filled), '.') << "] " << done_ << "/" << total_
                  << " thumbnails" << (failed_ > 0 ? ", " + std::to_string(failed_) + " failed" : "") << std::flush;
        if (done_ == total_) std::cerr << "\n";
    }

    // Before other text on stderr: ends the bar's line.
    void interrupt() {
        if (terminal_ && !quiet_ && done_ < total_) std::cerr << "\n";
    }

private:
    std::size_t total_, done_ = 0, failed_ = 0;
    bool quiet_, terminal_;
};

std::string signalName(int signal) {
    const char* name = sigabbrev_np(signal);
    return name != nullptr ? std::string("SIG") + name : std::to_string(signal);
}

// The last non-empty line of a child's stderr without the "rasterpipe thumbnail: " prefix and
// the input's name (the summary names it already).
std::string reasonFrom(const std::string& errors, const std::string& input) {
    std::istringstream lines(errors);
    std::string line, last;
    while (std::getline(lines, line))
        if (!line.empty()) last = line;
    const std::string prefix = "rasterpipe thumbnail: ";
    if (last.compare(0, prefix.size(), prefix) == 0) last.erase(0, prefix.size());
    if (last.compare(0, input.size() + 2, input + ": ") == 0) last.erase(0, input.size() + 2);
    return last;
}

RunningChild startChild(const std::vector<std::string>& words, std::size_t job) {
    int pipeEnds[2];
    if (pipe2(pipeEnds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, pipeEnds[1], STDERR_FILENO);
    std::vector<char*> argv;
    for (const std::string& word : words) argv.push_back(const_cast<char*>(word.c_str()));
    argv.push_back(nullptr);
    RunningChild child;
    child.job = job;
    int spawned = posix_spawn(&child.pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipeEnds[1]);
    if (spawned != 0) {
        close(pipeEnds[0]);
        throw std::runtime_error(std::string("cannot start rasterpipe thumbnail: ") + std::strerror(spawned));
    }
    child.errorPipe = pipeEnds[0];
    return child;
}

// Reads what is there; closes the pipe at end of file.
void readErrors(RunningChild& child) {
    char buffer[4096];
    ssize_t got = read(child.errorPipe, buffer, sizeof buffer);
    if (got > 0) {
        if (child.errors.size() < kMaxKeptErrorBytes) child.errors.append(buffer, static_cast<std::size_t>(got));
        return;
    }
    if (got < 0 && (errno == EINTR || errno == EAGAIN)) return;
    close(child.errorPipe);
    child.errorPipe = -1;
}

// Waits for a child whose pipe is closed; empty for success, else why it failed.
std::string finishChild(RunningChild& child, const std::string& input) {
    int status = 0;
    while (waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == kExitSuccess) return "";
    std::string reason = reasonFrom(child.errors, input);
    if (WIFSIGNALED(status)) return "killed by " + signalName(WTERMSIG(status)) + (reason.empty() ? "" : " (" + reason + ")");
    std::string code = "exit code " + std::to_string(WEXITSTATUS(status));
    return reason.empty() ? code : reason + " (" + code + ")";
}

int runThumbnails(const CLI::App& command, ThumbnailsOptions& o);

}  // namespace

CommandRunner defineThumbnailsCommand(CLI::App& command) {
    auto o = std::make_shared<ThumbnailsOptions>();
    command.footer(kThumbnailsFooter);
    command.add_option("DIR_OR_FILES", o->inputs, "folders (searched recursively for .gltf and .glb) and files");
    addValueOption(command, "-o,--output", "OUTDIR", "the folder of the pictures (created if missing)", o->outputFolder);
    addValueOption(command, "-s,--size", "S",
                   "each thumbnail's width and height in pixels (default 256; 1.." + std::to_string(kMaxImageDimension) + ")",
                   [o](const std::string& option, const std::string& text) { o->size = parseImageDimension(option, text); });
    addValueOption(command, "-j,--jobs", "N", "files rendered at once (default: one per hardware thread)",
                   [o](const std::string& option, const std::string& text) { o->jobs = parseThreadCount(option, text); });
    addValueOption(command, "--allow-outside", "PATH", "passed to each 'rasterpipe thumbnail' (see its --help)",
                   [o](const std::string& option, const std::string& path) {
                       std::error_code error;
                       if (path.empty() || !fs::exists(path, error)) throw InputError("", option, "no such file or folder: '" + path + "'");
                       o->allowOutside.push_back(path);
                   })
        ->group(kInputGroup);
    addValueOption(command, "--max-memory", "SIZE",
                   "the memory limit of all files rendered at once together, shared\n"
                   "evenly by the --jobs processes (default 3/4 of the physical memory)",
                   [o](const std::string& option, const std::string& text) { o->maxMemory = parseByteSize(option, text); })
        ->group(kInputGroup);
    addValueOption(command, "--max-input-size", "MiB", "passed to each 'rasterpipe thumbnail': a larger file fails",
                   [o](const std::string& option, const std::string& text) {
                       const double mebibytes = parseDouble(option, text);
                       if (!(mebibytes > 0)) throw InputError("", option, "must be a positive number of MiB, got " + text);
                       o->maxInputSize = text;
                   })
        ->group(kInputGroup);
    return [&command, o] { return runThumbnails(command, *o); };
}

namespace {

int runThumbnails(const CLI::App& command, ThumbnailsOptions& o) {
    rejectExtraWords(command, "thumbnails", "");
    if (o.inputs.empty()) throw InputError("", "", "no input given: name folders or files (see 'rasterpipe thumbnails --help')");
    if (o.outputFolder.empty()) throw InputError("", "", "no output folder given: use -o OUTDIR");
    const std::vector<ThumbnailJob> jobs = findThumbnailJobs(o.inputs, o.outputFolder);
    const int jobCount = std::max(1, std::min<int>(o.jobs.value_or(availableThreads()), static_cast<int>(std::max<std::size_t>(jobs.size(), 1))));
    const int threadsEach = std::max(1, availableThreads() / jobCount);
    const std::uint64_t memoryEach = std::max<std::uint64_t>(o.maxMemory.value_or(defaultMemoryLimit()) / static_cast<std::uint64_t>(jobCount), 1);

    std::error_code error;
    fs::create_directories(o.outputFolder, error);
    if (error || !fs::is_directory(o.outputFolder)) throw InputError(o.outputFolder, "-o", "cannot create the output folder: " + error.message());
    for (const ThumbnailJob& job : jobs) {
        fs::create_directories(job.output.parent_path(), error);
        if (error) throw InputError(job.output.parent_path().string(), "", "cannot create the folder: " + error.message());
    }
    if (!quiet()) {
        std::cerr << "rasterpipe thumbnails: " << jobs.size() << (jobs.size() == 1 ? " file" : " files") << ", " << jobCount
                  << (jobCount == 1 ? " job" : " jobs") << " at once\n";
    }

    const auto start = std::chrono::steady_clock::now();
    installStopRequestHandlers();
    Progress progress(jobs.size(), quiet());
    std::vector<RunningChild> running;
    std::vector<Failure> failures;
    std::size_t next = 0, rendered = 0;
    int stoppedBy = 0;
    while (next < jobs.size() || !running.empty()) {
        if (int signal = stopRequested(); signal != 0 && stoppedBy == 0) {
            stoppedBy = signal;
            for (const RunningChild& child : running) kill(child.pid, SIGTERM);
        }
        while (stoppedBy == 0 && next < jobs.size() && running.size() < static_cast<std::size_t>(jobCount)) {
            const ThumbnailJob& job = jobs[next];
            std::vector<std::string> words = {"rasterpipe", "thumbnail", job.input.string(), job.output.string(),
                                              "--size", std::to_string(o.size), "--threads", std::to_string(threadsEach),
                                              "--max-memory", std::to_string(memoryEach)};
            for (const std::string& path : o.allowOutside) words.insert(words.end(), {"--allow-outside", path});
            if (o.maxInputSize) words.insert(words.end(), {"--max-input-size", *o.maxInputSize});
            running.push_back(startChild(words, next));
            ++next;
        }
        std::vector<pollfd> watched;
        for (const RunningChild& child : running) watched.push_back({child.errorPipe, POLLIN, 0});
        if (poll(watched.data(), watched.size(), 200) < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
        for (std::size_t i = 0; i < watched.size(); ++i)
            if (watched[i].revents != 0) readErrors(running[i]);
        for (auto child = running.begin(); child != running.end();) {
            if (child->errorPipe >= 0) {
                ++child;
                continue;
            }
            const ThumbnailJob& job = jobs[child->job];
            std::string failure = finishChild(*child, job.input.string());
            if (failure.empty()) {
                ++rendered;
                if (!child->errors.empty()) {  // the warnings of a file that is written anyway
                    progress.interrupt();
                    std::cerr << child->errors;
                }
            } else if (stoppedBy == 0) {
                failures.push_back({child->job, failure});
            }
            if (stoppedBy == 0) progress.fileDone(job, failure);
            child = running.erase(child);
        }
    }
    const double seconds = millisecondsSince(start) / 1000.0;
    if (stoppedBy != 0) {
        progress.interrupt();
        std::cerr << "rasterpipe thumbnails: stopped by signal " << stoppedBy << " after " << rendered << " of " << jobs.size()
                  << " thumbnails\n";
        return 128 + stoppedBy;
    }
    std::sort(failures.begin(), failures.end(), [](const Failure& a, const Failure& b) { return a.job < b.job; });
    for (const Failure& failure : failures) {
        std::cerr << "rasterpipe thumbnails: failed: " << jobs[failure.job].input.string() << ": " << failure.reason << "\n";
    }
    if (!quiet() || !failures.empty()) {
        std::cerr << "rasterpipe thumbnails: " << rendered << " rendered, " << failures.size() << " failed in " << std::fixed
                  << std::setprecision(2) << seconds << " s (" << jobCount << (jobCount == 1 ? " job" : " jobs") << ", "
                  << o.outputFolder << ")\n";
    }
    return failures.empty() ? kExitSuccess : kExitFailure;
}

}  // namespace

}  // namespace rasterpipe::cli
