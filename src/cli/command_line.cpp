#include "command_line.hpp"

#include <algorithm>
#include <cstdint>
#include <iostream>

// Only the version macros: the executable does not link OpenImageIO (docs/performance.md,
// "Start-up"); this header is what the OpenImageIO module beside it was compiled with.
#include <OpenImageIO/oiioversion.h>

#include <rasterpipe/io/input_error.hpp>

#include "arguments.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

struct CommandEntry {
    const char* name;
    const char* summary;  // one line: `rasterpipe --help` lists it
    CommandRunner (*define)(CLI::App&);
    std::vector<std::string> (*rewriteWords)(std::vector<std::string>) = nullptr;
};

const CommandEntry kCommandEntries[] = {
    {"render", "render a JSON scene or a glTF 2.0 file to a PNG", defineRenderCommand},
    {"orient", "convert an orientation between every representation (docs/orientation.md)", defineOrientCommand},
    {"compare", "compare images the way golden-image tests do, with idiff's rules (docs/compare.md)", defineCompareCommand, withIdiffSpellings},
    {"trace", "follow a pixel or a triangle through every pipeline stage (docs/debugging.md)", defineTraceCommand},
    {"stages", "write one picture per space of the pipeline (docs/debugging.md)", defineStagesCommand},
    {"bench", "render a scene N times and print its frame times on one line", defineBenchCommand},
    {"animate", "render an animation frame by frame (docs/distributed.md)", defineAnimateCommand},
    {"thumbnail", "a square PNG of a model for file managers: the freedesktop thumbnailer", defineThumbnailCommand},
    {"thumbnails", "thumbnails of every glTF file in folders, in parallel, with a summary", defineThumbnailsCommand},
    {"turntable", "an animated GIF of the camera orbiting the framed model", defineTurntableCommand},
    {"drift", "accumulated round-off of incremental rotation, per update strategy", defineDriftCommand},
};

constexpr const char* kProgramDescription =
    "rasterpipe: a CPU software rasterizer; a headless glTF and JSON scene to PNG tool";

constexpr const char* kProgramFooter = R"(Every command takes --help (its options and examples), -q/--quiet and -v/--verbose.
Every command that loads a SCENE also takes --allow-outside PATH and --max-memory SIZE
(docs/reliability.md).

Examples:
  rasterpipe render scenes/showcase.json -o showcase.png --width 800
  rasterpipe orient fixed-xyz:0,90,0 --to quat,axis-angle
  rasterpipe compare actual.png expected.png --fail 0.004 --diff diff.png

Exit codes: 0 success, 1 images differ (compare), 2 bad input or usage (or over a limit),
3 internal error, 4 the OpenImageIO module (librasterpipe_oiio.so) is missing
(README.md, "Exit codes").)";

// A ParseError of CLI11 as our message: the option and what is wrong with it.
InputError asInputError(const CLI::ParseError& error, const std::string& commandName) {
    std::string message = error.what();
    // ArgumentMismatch::TypedAtLeast: "--frames: 1 required N missing".
    std::size_t colon = message.find(": ");
    if (error.get_name() == "ArgumentMismatch" && colon != std::string::npos && message.find(" required ") != std::string::npos &&
        message.size() >= 7 && message.compare(message.size() - 7, 7, "missing") == 0) {
        return InputError("", message.substr(0, colon), "expects a value");
    }
    return InputError("", "", message + " (see 'rasterpipe " + commandName + " --help')");
}

}  // namespace

const Command* CommandLine::find(const std::string& name) const {
    for (const Command& command : commands)
        if (command.app->get_name() == name) return &command;
    return nullptr;
}

CommandLine makeCommandLine(const std::string& onlyCommand) {
    CommandLine line;
    line.program = std::make_unique<CLI::App>(kProgramDescription, "rasterpipe");
    CLI::App& program = *line.program;
    program.footer(kProgramFooter);
    program.set_help_flag("-h,--help", "print this help and exit");
    // Answered by main() before parsing; declared so that --help, the man page and the
    // completion list it.
    program.add_flag_function("--version", [](std::int64_t) {}, "print the version of rasterpipe and of the libraries it was built with");
    program.require_subcommand(0, 1);
    for (const CommandEntry& entry : kCommandEntries) {
        CLI::App* app = program.add_subcommand(entry.name, entry.summary);
        // Words CLI11 does not know are left for rejectExtraWords, whose messages are ours.
        app->allow_extras();
        app->set_help_flag("-h,--help", "print this help and exit");
        // Declaring every command's options costs about a millisecond of start-up (measured
        // on `orient`); a process that runs one command declares only that one's.
        if (!onlyCommand.empty() && onlyCommand != entry.name) {
            line.commands.push_back({app, nullptr, entry.rewriteWords});
            continue;
        }
        CommandRunner run = entry.define(*app);
        addFlag(*app, "-q,--quiet", "no success line, notes or progress (errors and input warnings are\nstill printed)",
                verbosity().quiet)
            ->group("Output");
        addFlag(*app, "-v,--verbose", "more detail on stderr where the command has it (stage times)", verbosity().verbose)
            ->group("Output");
        line.commands.push_back({app, std::move(run), entry.rewriteWords});
    }
    return line;
}

std::string versionText() {
    return std::string("rasterpipe ") + RASTERPIPE_VERSION + "\nbuilt with OpenImageIO " + OIIO_VERSION_STRING +
           ", tinygltf " + RASTERPIPE_TINYGLTF_VERSION + "\n";
}

bool parseCommandWords(const CommandLine& line, const Command& command, std::vector<std::string> words) {
    const std::string name = command.app->get_name();
    // --help wins over everything else on the line, a bad option included.
    if (std::find_if(words.begin(), words.end(), [](const std::string& w) { return w == "--help" || w == "-h"; }) !=
        words.end()) {
        std::cout << command.app->help("rasterpipe");
        return false;
    }
    if (command.rewriteWords != nullptr) words = command.rewriteWords(std::move(words));
    words.insert(words.begin(), name);
    std::reverse(words.begin(), words.end());  // CLI11 takes the words last first
    try {
        line.program->parse(std::move(words));
    } catch (const CLI::ParseError& error) {
        throw asInputError(error, name);
    }
    return true;
}

}  // namespace rasterpipe::cli
