// The whole command line of rasterpipe as one CLI11 tree: the program, its commands (in the
// order `rasterpipe --help` lists them), each with its options and the shared --quiet and
// --verbose. main() parses argv with it; the manual generator (manual_generator.cpp) walks it
// to write the man page and the bash completion, so that both say exactly what --help says.
//
// Implements: building the tree, the version text, parsing a command's words into its options
// with the messages and exit codes of exit_codes.hpp.
// Does not implement: any command (command_<name>.cpp), or reporting the errors a command
// throws while it runs (main.cpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace rasterpipe::cli {

struct Command {
    CLI::App* app = nullptr;  // owned by CommandLine::program
    CommandRunner run;
    // Rewrites the words before CLI11 sees them (compare: idiff's spellings), or nullptr.
    std::vector<std::string> (*rewriteWords)(std::vector<std::string>) = nullptr;
};

struct CommandLine {
    std::unique_ptr<CLI::App> program;
    std::vector<Command> commands;

    // The command named `name`, or nullptr.
    const Command* find(const std::string& name) const;
};

// Built fresh for each process: CLI11 binds options to the runners' state. With
// `onlyCommand`, the other commands are declared by name and summary alone (no options, no
// runner): enough for `rasterpipe --help`, not for running or documenting them.
CommandLine makeCommandLine(const std::string& onlyCommand = "");

// `rasterpipe --version`: this version, and the OpenImageIO and tinygltf versions it was
// built against.
std::string versionText();

// Parses `words` (the words after the command's name) into `command`'s options. Throws
// InputError ("--frames: expects a value", "--fast: unknown option (see …)") for a bad
// command line; returns false when the words ask for --help, which it has printed.
bool parseCommandWords(const CommandLine& line, const Command& command, std::vector<std::string> words);

}  // namespace rasterpipe::cli
