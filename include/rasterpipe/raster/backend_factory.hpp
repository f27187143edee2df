// Choosing a rasterizer back end by name: `--backend reference|tiled` on every rendering
// command, and the factory behind it.
//
// Implements: the two back ends' names, parsing them, and making one.
// Does not implement: plug-in back ends (the set is closed: both are built into the library).
#pragma once

#include <memory>
#include <optional>
#include <string_view>

#include <rasterpipe/raster/raster_backend.hpp>

namespace rasterpipe {

enum class RasterBackendKind {
    Reference,  // one triangle at a time, every sample of its bounding box: the oracle
    Tiled,      // binned into tiles, rasterized in parallel, shaded in quad batches: the fast one
};

// The fast back end is the default; the reference back end is the definition it is checked
// against (docs/performance.md lists where their colours may differ, and why).
inline constexpr RasterBackendKind kDefaultRasterBackend = RasterBackendKind::Tiled;

// "reference", "tiled".
const char* rasterBackendName(RasterBackendKind kind);

// The kind named `name`, or nothing for an unknown name.
std::optional<RasterBackendKind> parseRasterBackendName(std::string_view name);

std::unique_ptr<RasterBackend> makeRasterBackend(RasterBackendKind kind);

}  // namespace rasterpipe
