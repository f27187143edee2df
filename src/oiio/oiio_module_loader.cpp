// Finding and loading the OpenImageIO module (oiio/oiio_module.hpp) on first use.
#include <rasterpipe/oiio/oiio_module.hpp>

#include <dlfcn.h>

#include <system_error>
#include <vector>

// Defined by oiio_module_entry.cpp. A program that links that code in (the unit tests, the
// benchmarks) gets it directly; in the `rasterpipe` executable, which must not link
// OpenImageIO, this weak reference stays null and the module is loaded with dlopen.
extern "C" [[gnu::weak]] const rasterpipe::OiioModule* rasterpipe_oiio_module_v3();

namespace rasterpipe {

namespace {

struct LoadedModule {
    const OiioModule* module = nullptr;
    std::string problem;  // why not, when module is null
};

// Where the module may be, in order: next to the executable (a build tree: the module is
// built into the executable's directory), then the install tree's lib/rasterpipe, as a
// path relative to the executable's directory fixed at configure time (CMake's
// GNUInstallDirs), so that an installed tree can be moved.
std::vector<std::filesystem::path> candidatePaths(std::string& problem) {
    std::error_code error;
    std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) {
        problem = "cannot find the running executable (/proc/self/exe: " + error.message() + ")";
        return {};
    }
    std::filesystem::path directory = executable.parent_path();
    return {directory / kOiioModuleFileName,
            (directory / RASTERPIPE_OIIO_MODULE_RELATIVE_DIR / kOiioModuleFileName).lexically_normal()};
}

LoadedModule loadModule() {
    if (rasterpipe_oiio_module_v3) return {rasterpipe_oiio_module_v3(), ""};
    LoadedModule loaded;
    std::vector<std::filesystem::path> candidates = candidatePaths(loaded.problem);
    if (candidates.empty()) return loaded;
    for (const std::filesystem::path& path : candidates) {
        std::error_code error;
        if (!std::filesystem::exists(path, error)) continue;
        // RTLD_LOCAL: the module's copies of our code and OpenImageIO's symbols stay its own.
        // RTLD_NOW: a library of the chain that does not fit fails here, with dlerror's
        // reason, not in the middle of a command (RTLD_LAZY measured no faster).
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            loaded.problem = dlerror();
            return loaded;
        }
        auto entry = reinterpret_cast<const OiioModule* (*)()>(dlsym(handle, kOiioModuleEntryPoint));
        if (!entry) {
            loaded.problem = path.string() + " is not a rasterpipe OpenImageIO module of interface version " +
                             std::to_string(kOiioModuleInterfaceVersion) + " (no " + kOiioModuleEntryPoint + ")";
            return loaded;
        }
        const OiioModule* module = entry();
        if (module->interfaceVersion() != kOiioModuleInterfaceVersion ||
            std::string(module->rasterpipeVersion()) != RASTERPIPE_VERSION) {
            loaded.problem = path.string() + " belongs to rasterpipe " + module->rasterpipeVersion() +
                             ", this is rasterpipe " + RASTERPIPE_VERSION;
            return loaded;
        }
        loaded.module = module;
        return loaded;
    }
    loaded.problem = "neither " + candidates[0].string() + " nor " + candidates[1].string() +
                     " exists (the module is built and installed with the rasterpipe executable)";
    return loaded;
}

}  // namespace

const OiioModule& oiioModule(const std::string& purpose) {
    // Loaded once; a magic static is thread-safe (C++11 §6.7).
    static const LoadedModule loaded = loadModule();
    if (!loaded.module) {
        throw OiioModuleUnavailable(std::string("cannot load the OpenImageIO module ") + kOiioModuleFileName +
                                    ", which rasterpipe needs " + purpose + ": " + loaded.problem);
    }
    return *loaded.module;
}

}  // namespace rasterpipe
