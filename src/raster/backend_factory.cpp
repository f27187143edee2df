#include <rasterpipe/raster/backend_factory.hpp>

namespace rasterpipe {

const char* rasterBackendName(RasterBackendKind kind) {
    return kind == RasterBackendKind::Reference ? "reference" : "tiled";
}

std::optional<RasterBackendKind> parseRasterBackendName(std::string_view name) {
    if (name == "reference") return RasterBackendKind::Reference;
    if (name == "tiled") return RasterBackendKind::Tiled;
    return std::nullopt;
}

std::unique_ptr<RasterBackend> makeRasterBackend(RasterBackendKind kind) {
    return kind == RasterBackendKind::Reference ? makeReferenceBackend() : makeTiledBackend();
}

}  // namespace rasterpipe
