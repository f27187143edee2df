// Timing the stages for `--stats` (PipelineCounts, RasterTimes): wall time on the monotonic
// clock, in milliseconds.
#pragma once

#include <chrono>

namespace rasterpipe {

using StageClock = std::chrono::steady_clock;

inline double millisecondsBetween(StageClock::time_point start, StageClock::time_point end) {
    return std::chrono::duration<double, std::milli>(end - start).count();
}

inline double millisecondsSince(StageClock::time_point start) { return millisecondsBetween(start, StageClock::now()); }

}  // namespace rasterpipe
