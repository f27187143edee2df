// What `rasterpipe thumbnails DIR_OR_FILES… -o OUTDIR` renders, and where each picture goes:
// every .gltf and .glb (any case) found in a folder and its subfolders (symbolic links to
// folders are not followed, so a loop cannot make the walk endless), or a file named
// directly (whatever its extension: the user chose it). A picture's name mirrors the input's
// path relative to the folder it was found in, with .png for the extension: DIR/a.glb →
// OUTDIR/a.png, DIR/sub/b.gltf → OUTDIR/sub/b.png; a file named directly goes to
// OUTDIR/NAME.png. Inputs whose names differ only in the extension (a.gltf beside a.glb) keep
// it: OUTDIR/a.gltf.png and OUTDIR/a.glb.png.
//
// Implements: the walk (in sorted order, so the list and the summary are the same run to
// run) and the names. Throws InputError for an argument that does not exist and for two
// inputs that would still write the same picture (DIR1/x.glb and DIR2/x.glb both give
// OUTDIR/x.png), naming both, before anything is rendered. Does not implement: rendering (command_thumbnails.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace rasterpipe::cli {

struct ThumbnailJob {
    std::filesystem::path input;
    std::filesystem::path output;
};

std::vector<ThumbnailJob> findThumbnailJobs(const std::vector<std::string>& arguments, const std::filesystem::path& outputFolder);

}  // namespace rasterpipe::cli
