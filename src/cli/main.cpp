// rasterpipe: the command-line tool. Parses the command line (command_line.hpp: CLI11), runs
// the command and turns the kinds of failure into the documented exit codes (exit_codes.hpp).
#include <malloc.h>

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/interrupt.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>

#include "command_line.hpp"
#include "exit_codes.hpp"

namespace {

// glibc serves blocks of 128 KiB and more (up to 32 MiB, adaptively) with mmap and returns
// them to the kernel when freed, so every frame's per-frame vectors (clip-space copies of a
// mesh, screen triangles: megabytes) came back as fresh pages to fault in and clear: a fifth
// of a 100 k-triangle frame in `bench` (perf: pvm_irq_enable, clear_page_erms). Keeping blocks
// below 256 MiB on the heap, and the heap from shrinking below 512 MiB of free space, lets the
// next frame reuse them. Peak memory is unchanged (the same blocks, reused); memory freed at
// the end is not handed back before exit, which for a command-line tool costs nothing.
void keepFreedMemoryForReuse() {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace rasterpipe::cli;
    keepFreedMemoryForReuse();
    // SIGINT and SIGTERM remove the output file in flight and exit 130 / 143 (interrupt.hpp).
    rasterpipe::installInterruptHandlers();
    if (argc < 2) {
        std::cerr << makeCommandLine().program->help();
        return kExitBadInput;
    }
    std::string command = argv[1];
    // Answered before the command line is built: --version stays as fast as a process can be.
    if (command == "--version" || command == "version") {
        std::cout << versionText();
        return kExitSuccess;
    }
    try {
        const bool help = command == "--help" || command == "-h" || command == "help";
        CommandLine line = makeCommandLine(help ? "" : command);
        if (help) {
            std::cout << line.program->help();
            return kExitSuccess;
        }
        const Command* found = line.find(command);
        if (found == nullptr) {
            std::cerr << "rasterpipe: unknown command '" << command << "' (run 'rasterpipe --help' for the list)\n";
            return kExitBadInput;
        }
        if (!parseCommandWords(line, *found, std::vector<std::string>(argv + 2, argv + argc))) return kExitSuccess;
        return found->run();
    } catch (const rasterpipe::InputError& error) {
        std::cerr << "rasterpipe " << command << ": " << error.what() << "\n";
        return kExitBadInput;
    } catch (const rasterpipe::OiioModuleUnavailable& error) {
        std::cerr << "rasterpipe " << command << ": " << error.what() << "\n";
        return kExitMissingModule;
    } catch (const std::bad_alloc&) {
        // The limits (docs/reliability.md, "Limits") are meant to refuse such input first: an
        // allocation that fails anyway is an estimate that was wrong, a bug.
        std::cerr << "rasterpipe " << command << ": internal error: out of memory although the input was within "
                     "--max-memory (please report it); a lower --max-memory refuses it cleanly\n";
        return kExitInternalError;
    } catch (const std::exception& error) {
        std::cerr << "rasterpipe " << command << ": internal error: " << error.what() << "\n";
        return kExitInternalError;
    }
}
