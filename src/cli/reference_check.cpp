#include "reference_check.hpp"

#include <iostream>
#include <system_error>

#include <rasterpipe/compare/compare_request.hpp>
#include <rasterpipe/image/png_writer.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "exit_codes.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

namespace fs = std::filesystem;

fs::path besideReference(const fs::path& reference, const char* suffix) {
    fs::path result = reference;
    result.replace_filename(reference.stem().string() + suffix);
    return result;
}

void removeLeftovers(const fs::path& reference) {
    std::error_code ignored;  // absent is the usual case
    fs::remove(referenceActualPath(reference), ignored);
    fs::remove(referenceDiffPath(reference), ignored);
}

}  // namespace

fs::path referenceActualPath(const fs::path& reference) { return besideReference(reference, ".actual.png"); }
fs::path referenceDiffPath(const fs::path& reference) { return besideReference(reference, ".diff.png"); }

void validateReferenceCheck(const ReferenceCheck& check) {
    const std::string name = check.reference.string();
    if (!hasExtension(check.reference, {".png"})) throw InputError(name, "--reference", "the reference must be a .png file");
    const fs::path folder = check.reference.parent_path();
    if (!folder.empty() && !fs::is_directory(folder)) throw InputError(name, "--reference", "the reference's folder does not exist");
    try {
        compare::validateThresholds(check.thresholds);
    } catch (const InputError& error) {
        // The message names compare's option (--fail); here it is --reference-fail.
        const std::string& place = error.place();
        if (place.rfind("--", 0) != 0) throw;
        throw InputError(error.file(), "--reference-" + place.substr(2), error.problem());
    }
}

int checkAgainstReference(const ReferenceCheck& check, const Srgb8Image& rendered) {
    const fs::path& reference = check.reference;
    std::error_code error;
    const bool exists = fs::exists(reference, error);
    if (!exists || check.update) {
        writeSrgb8Png(reference, rendered);
        removeLeftovers(reference);
        std::cerr << "rasterpipe render: " << (exists ? "replaced the reference " : "no reference yet: wrote ")
                  << reference.string() << " (" << rendered.width << "x" << rendered.height << "); check it before committing it\n";
        return kExitSuccess;
    }
    const fs::path actual = referenceActualPath(reference);
    writeSrgb8Png(actual, rendered);
    compare::CompareRequest request;
    request.actual = actual.string();
    request.expected = reference.string();
    request.thresholds = check.thresholds;
    request.diff = referenceDiffPath(reference);
    compare::CompareOutcome outcome;
    try {
        outcome = oiioModule("to compare the render with its reference").runComparison(request);
    } catch (...) {
        removeLeftovers(reference);  // exit 2 leaves no output
        throw;
    }
    if (outcome != compare::CompareOutcome::Fail) {
        removeLeftovers(reference);
        return kExitSuccess;
    }
    std::cerr << "rasterpipe render: the render differs from " << reference.string() << ": wrote " << actual.string()
              << " and " << request.diff->string() << " (--reference-update replaces the reference)\n";
    return kExitFailure;
}

}  // namespace rasterpipe::cli
