// Placeholder while the tiled back end is written: it draws with the reference back end.
#include <rasterpipe/raster/backend_factory.hpp>

namespace rasterpipe {

std::unique_ptr<RasterBackend> makeTiledBackend() { return makeReferenceBackend(); }

}  // namespace rasterpipe
