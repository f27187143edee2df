// rasterpipe_manual OUT.1 OUT.bash: writes the man page rasterpipe.1 and the bash completion
// script from the command line itself (command_line.hpp), at build time, so that both say
// exactly what `rasterpipe --help` and `rasterpipe COMMAND --help` say, and list every
// command and option there is.
//
// Implements: the man page (man(7) macros: NAME, SYNOPSIS, DESCRIPTION with the program's
// help, COMMANDS with each command's help verbatim, EXIT STATUS, SEE ALSO) and the
// completion function (commands; each command's options; the values of options whose value
// is a fixed list such as tiled|reference; file names otherwise).
// Does not implement: installing them (src/cli/CMakeLists.txt), or man pages per command.
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command_line.hpp"

namespace {

using rasterpipe::cli::Command;
using rasterpipe::cli::CommandLine;

// A line of text in roff: backslashes escaped, a leading . or ' (a request) defused, and
// hyphens as \- so that options print as the ASCII they are and can be searched for.
std::string roffLine(const std::string& line) {
    std::string out;
    if (!line.empty() && (line[0] == '.' || line[0] == '\'')) out += "\\&";
    for (char c : line) {
        if (c == '\\') out += "\\e";
        else if (c == '-') out += "\\-";
        else out += c;
    }
    return out;
}

// Verbatim text (no filling, no adjusting): the help as a terminal shows it.
std::string roffVerbatim(const std::string& text) {
    std::string out = ".nf\n";
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) out += roffLine(line) + "\n";
    return out + ".fi\n";
}

std::string manPage(const CommandLine& line) {
    std::ostringstream page;
    page << ".TH RASTERPIPE 1 \"\" \"rasterpipe " << RASTERPIPE_VERSION << "\" \"User Commands\"\n";
    page << ".SH NAME\nrasterpipe \\- " << roffLine("a CPU software rasterizer: glTF 2.0 and JSON scenes to PNG, headless") << "\n";
    page << ".SH SYNOPSIS\n";
    for (const Command& command : line.commands) {
        page << ".B rasterpipe " << command.app->get_name() << "\n.RI [ OPTIONS ]\n.br\n";
    }
    page << ".B rasterpipe \\-\\-version\n.br\n.B rasterpipe \\-\\-help\n";
    page << ".SH DESCRIPTION\n" << roffVerbatim(line.program->help());
    page << ".SH COMMANDS\n";
    for (const Command& command : line.commands) {
        page << ".SS " << command.app->get_name() << "\n" << roffVerbatim(command.app->help("rasterpipe"));
    }
    page << ".SH EXIT STATUS\n"
         << roffVerbatim("0    success (compare: pass or warn)\n"
                         "1    compare: the images differ beyond the thresholds\n"
                         "2    bad input or usage, or input over a limit; nothing is written\n"
                         "3    internal error (a bug: please report it)\n"
                         "4    the OpenImageIO module librasterpipe_oiio.so is missing\n"
                         "130, 143  interrupted by SIGINT or SIGTERM (129: SIGHUP)");
    page << ".SH SEE ALSO\n" << roffLine("idiff(1); the documents in docs/ of the source: scene-format.md, reliability.md, debugging.md") << "\n";
    return page.str();
}

// The alternatives of a value such as "tiled|reference", when every one is a literal word
// (lower case, digits, '-'); empty for a placeholder such as "N|NAME|all" or "FILE".
std::vector<std::string> literalChoices(const std::string& typeName) {
    std::vector<std::string> choices;
    std::string current;
    for (char c : typeName + "|") {
        if (c == '|') {
            if (current.empty()) return {};
            choices.push_back(current);
            current.clear();
        } else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-') {
            current += c;
        } else {
            return {};
        }
    }
    return choices.size() > 1 ? choices : std::vector<std::string>{};
}

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& word : words) out += (out.empty() ? "" : " ") + word;
    return out;
}

std::string completionScript(const CommandLine& line) {
    std::vector<std::string> commands;
    for (const Command& command : line.commands) commands.push_back(command.app->get_name());
    std::ostringstream script;
    script << "# bash completion for rasterpipe, generated from its command line by rasterpipe_manual\n"
              "# (src/cli/manual_generator.cpp): do not edit.\n"
              "_rasterpipe() {\n"
              "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}\n"
              "    if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
              "        COMPREPLY=($(compgen -W \""
           << join(commands) << " --help --version\" -- \"$cur\"))\n"
              "        return\n"
              "    fi\n"
              "    local options=\"\"\n"
              "    case \"${COMP_WORDS[1]} $prev\" in\n";
    for (const Command& command : line.commands) {
        for (const CLI::Option* option : command.app->get_options()) {
            std::vector<std::string> choices = literalChoices(option->get_type_name());
            if (choices.empty() || option->get_lnames().empty()) continue;
            script << "        \"" << command.app->get_name() << " --" << option->get_lnames().front()
                   << "\") COMPREPLY=($(compgen -W \"" << join(choices) << "\" -- \"$cur\")); return ;;\n";
        }
    }
    script << "    esac\n    case \"${COMP_WORDS[1]}\" in\n";
    for (const Command& command : line.commands) {
        std::vector<std::string> names;
        for (const CLI::Option* option : command.app->get_options()) {
            for (const std::string& name : option->get_snames()) names.push_back("-" + name);
            for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
        }
        script << "        " << command.app->get_name() << ") options=\"" << join(names) << "\" ;;\n";
    }
    script << "    esac\n"
              "    if [[ $cur == -* ]]; then\n"
              "        COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
              "    else\n"
              "        COMPREPLY=($(compgen -f -- \"$cur\"))\n"
              "    fi\n"
              "}\n"
              "complete -o filenames -o bashdefault -F _rasterpipe rasterpipe\n";
    return script.str();
}

bool writeFile(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) std::cerr << "rasterpipe_manual: cannot write " << path << "\n";
    return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: rasterpipe_manual OUT.1 OUT.bash\n";
        return 2;
    }
    CommandLine line = rasterpipe::cli::makeCommandLine();
    return writeFile(argv[1], manPage(line)) && writeFile(argv[2], completionScript(line)) ? 0 : 1;
}
