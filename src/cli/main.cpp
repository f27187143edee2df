// rasterpipe: the command-line tool. Dispatches to one function per subcommand and turns
// the kinds of failure into the documented exit codes (exit_codes.hpp).
#include <malloc.h>

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/interrupt.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace {

constexpr const char* kUsage = R"(usage: rasterpipe COMMAND [ARGS...]

commands:
  render SCENE -o OUT.png [--width W] [--height H] [--samples N] [--background #RRGGBB]
         [--precision double|float] [--scene N] [--camera N|NAME]
                         render a JSON scene or a glTF 2.0 file to a PNG
  orient SPEC [--to REPR,...] [--json] | orient --batch
                         convert an orientation between every representation
  compare ACTUAL EXPECTED [--fail X] [--failpercent P] [--hardfail X] [--warn X]
          [--warnpercent P] [--hardwarn X] [--minssim S] [--json] [--diff D.png]
          [--side-by-side S.png]
  compare --dir ACTUAL_DIR EXPECTED_DIR [--report R.html] [thresholds]
                         compare images the way golden-image tests do (idiff's rules)
  trace SCENE --pixel X,Y | --triangle MESH:PRIMITIVE:INDEX [--json]
                         follow a pixel or a triangle through every pipeline stage
  stages SCENE -o DIR [--force]
                         write one picture per space of the pipeline
  bench SCENE [--frames N] [--backend B] [--threads T]
                         render a scene N times and print its frame times on one line
  animate SCENE -o frames/%04d.png [--fps F] [--frames A:B | --duration S]
          [--shard I/N] [--skip-existing]
                         render an animation frame by frame (docs/distributed.md)
  drift --csv OUT.csv --chart OUT.png [--steps N] [--delta DEG] [--precision float|double]
                         accumulated round-off of incremental rotation, per update strategy
  --version              print the version

every command that loads a SCENE also takes --allow-outside PATH and --max-memory SIZE
(docs/reliability.md)

exit codes: 0 success, 1 images differ (compare), 2 bad input or usage (or over a limit),
            3 internal error, 4 the OpenImageIO module (librasterpipe_oiio.so) is missing
run 'rasterpipe COMMAND --help' for a command's options
)";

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
        std::cerr << kUsage;
        return kExitBadInput;
    }
    std::string command = argv[1];
    Arguments args(argv + 2, argv + argc);
    try {
        if (command == "render") return runRender(args);
        if (command == "orient") return runOrient(args);
        if (command == "compare") return runCompare(args);
        if (command == "trace") return runTrace(args);
        if (command == "stages") return runStages(args);
        if (command == "bench") return runBench(args);
        if (command == "animate") return runAnimate(args);
        if (command == "drift") return runDrift(args);
        if (command == "--version" || command == "version") {
            std::cout << "rasterpipe " << RASTERPIPE_VERSION << "\n";
            return kExitSuccess;
        }
        if (command == "--help" || command == "-h" || command == "help") {
            std::cout << kUsage;
            return kExitSuccess;
        }
        std::cerr << "rasterpipe: unknown command '" << command << "'\n" << kUsage;
        return kExitBadInput;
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
