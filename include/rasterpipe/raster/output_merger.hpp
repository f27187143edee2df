// The output merger: depth test, depth write and blending of one shaded fragment into the
// samples it covers. Shared by every back end, so that they agree on these rules.
#pragma once

#include <cstdint>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/raster/raster_backend.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

namespace rasterpipe {

// Bit s of the returned mask is set for each covered sample s whose depth passes the LESS
// test (or every covered sample when the test is off). Writes nothing.
std::uint32_t depthTestSamples(const Framebuffer& target, int x, int y, std::uint32_t coverage,
                               const float* sampleDepths, const DrawState& state);

// Writes colour (blended per `state`) and, when enabled, depth to the samples in `mask`.
void writeSamples(Framebuffer& target, int x, int y, std::uint32_t mask, const float* sampleDepths, Vec4f color,
                  const DrawState& state);

}  // namespace rasterpipe
