#include "thumbnail_inputs.hpp"

#include <algorithm>
#include <map>
#include <system_error>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/scene/scene_file.hpp>

namespace rasterpipe::cli {

namespace fs = std::filesystem;

std::vector<ThumbnailJob> findThumbnailJobs(const std::vector<std::string>& arguments, const fs::path& outputFolder) {
    std::vector<ThumbnailJob> jobs;
    for (const std::string& argument : arguments) {
        std::error_code error;
        const fs::path path = argument;
        if (fs::is_directory(path, error)) {
            std::vector<fs::path> found;
            fs::recursive_directory_iterator walk(path, fs::directory_options::skip_permission_denied, error);
            if (error) throw InputError(argument, "", "cannot read the folder: " + error.message());
            for (auto end = fs::recursive_directory_iterator(); walk != end; walk.increment(error)) {
                if (error) throw InputError(argument, "", "cannot read the folder: " + error.message());
                std::error_code ignored;
                if (walk->is_regular_file(ignored) && hasExtension(walk->path(), {".gltf", ".glb"})) found.push_back(walk->path());
            }
            std::sort(found.begin(), found.end());
            for (const fs::path& file : found) {
                jobs.push_back({file, (outputFolder / file.lexically_relative(path)).replace_extension(".png")});
            }
        } else if (fs::is_regular_file(path, error)) {
            jobs.push_back({path, (outputFolder / path.filename()).replace_extension(".png")});
        } else {
            throw InputError(argument, "", "no such file or folder");
        }
    }
    // a.gltf beside a.glb: both keep their extension (a.gltf.png, a.glb.png).
    std::map<fs::path, int> uses;
    for (const ThumbnailJob& job : jobs) ++uses[job.output.lexically_normal()];
    for (ThumbnailJob& job : jobs) {
        if (uses[job.output.lexically_normal()] > 1) job.output.replace_filename(job.input.filename().string() + ".png");
    }
    std::map<fs::path, const ThumbnailJob*> byOutput;
    for (const ThumbnailJob& job : jobs) {
        auto [where, added] = byOutput.emplace(job.output.lexically_normal(), &job);
        if (!added) {
            throw InputError(job.input.string(), "", "would write the same picture as " + where->second->input.string() + " (" +
                                                         job.output.string() + "): name them apart");
        }
    }
    return jobs;
}

}  // namespace rasterpipe::cli
