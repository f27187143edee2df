// Running a command line for the CLI tests: exit code, standard output and standard error.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace rasterpipe::compare::testing {

struct CommandResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// Single quotes for /bin/sh.
inline std::string shellQuote(const std::string& word) {
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs `command` (already quoted) with stdout and stderr captured in files under `scratch`.
inline CommandResult runCommand(const std::string& command, const std::filesystem::path& scratch) {
    std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
    std::string line = command + " >" + shellQuote(out.string()) + " 2>" + shellQuote(err.string());
    int status = std::system(line.c_str());
    CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = readFile(out);
    result.err = readFile(err);
    return result;
}

}  // namespace rasterpipe::compare::testing
