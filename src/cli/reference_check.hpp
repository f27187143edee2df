// `rasterpipe render … --reference REF.png`: a project's golden picture as one flag. The
// render is compared with REF by `rasterpipe compare`'s metric and thresholds (the same
// comparison, compare/compare_request.hpp, run in the OpenImageIO module; thresholds from
// --reference-fail, --reference-failpercent, …, threshold_arguments.hpp; idiff's defaults:
// any difference fails, as the renderer is deterministic).
//
//   REF missing            REF is written; a note on stderr says so; exit 0.
//   --reference-update     REF is replaced (written as if missing); exit 0.
//   REF exists, passes     (or only warns) exit 0; no other file is left.
//   REF exists, fails      exit 1; beside REF: REF.actual.png (the render) and REF.diff.png
//                          (compare --diff's picture), named as the golden tests name theirs
//                          (docs/golden-tests.md): golden/cube.png → golden/cube.actual.png,
//                          golden/cube.diff.png.
//   cannot compare         (another size or channel count, an unreadable REF) exit 2, and
//                          REF.actual.png is removed again: exit 2 writes nothing.
// Every file is written atomically; a pass, a new or an updated reference removes the
// REF.actual.png and REF.diff.png an earlier failure left, since they no longer describe REF.
//
// Does not implement: the comparison (src/compare), rendering (command_render.cpp).
#pragma once

#include <filesystem>

#include <rasterpipe/compare/thresholds.hpp>
#include <rasterpipe/image/framebuffer.hpp>

namespace rasterpipe::cli {

struct ReferenceCheck {
    std::filesystem::path reference;  // REF.png
    compare::Thresholds thresholds;
    bool update = false;  // --reference-update
};

// REF.actual.png and REF.diff.png for REF.png.
std::filesystem::path referenceActualPath(const std::filesystem::path& reference);
std::filesystem::path referenceDiffPath(const std::filesystem::path& reference);

// Throws InputError before anything is rendered when REF is not a .png, its folder does
// not exist, or the thresholds are invalid.
void validateReferenceCheck(const ReferenceCheck& check);

// Compares (or writes) as the table above says; returns the exit code (0 or 1). Throws
// InputError when the two cannot be compared.
int checkAgainstReference(const ReferenceCheck& check, const Srgb8Image& rendered);

}  // namespace rasterpipe::cli
