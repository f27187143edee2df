// The one exception type for bad user input (scene files, glTF files, images, command-line
// values). It carries the file and the place inside it so that every message reads
// "FILE: PLACE: PROBLEM", and the CLI maps it to exit code 2 (see src/cli/exit_codes.hpp).
#pragma once

#include <stdexcept>
#include <string>

namespace rasterpipe {

class InputError : public std::runtime_error {
public:
    // `file` may be empty (a command-line value); `place` may be empty (the whole file),
    // a key path such as "objects[3].color", or "line 4, column 7".
    InputError(std::string file, std::string place, std::string problem)
        : std::runtime_error(compose(file, place, problem)),
          file_(std::move(file)),
          place_(std::move(place)),
          problem_(std::move(problem)) {}

    const std::string& file() const { return file_; }
    const std::string& place() const { return place_; }
    const std::string& problem() const { return problem_; }

private:
    static std::string compose(const std::string& file, const std::string& place, const std::string& problem) {
        std::string s;
        if (!file.empty()) s += file + ": ";
        if (!place.empty()) s += place + ": ";
        return s + problem;
    }
    std::string file_, place_, problem_;
};

}  // namespace rasterpipe
