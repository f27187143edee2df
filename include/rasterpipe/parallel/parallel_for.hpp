// Parallel loops over index ranges, on oneTBB (within the ThreadLimit of thread_limit.hpp).
//
// Implements: running body(begin, end) over consecutive pieces of [0, count) in parallel.
// Each index is handled exactly once, by one call; what a body writes at index i must depend
// only on i, so that results do not depend on how the range was split or on the thread count.
// Does not implement: reductions (callers write per-index or per-piece results and combine
// them in order themselves), cancellation.
#pragma once

#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace rasterpipe {

// Calls body(begin, end) for pieces of at least `grain` indices (except the last); serially
// when count ≤ grain.
template <class Body>
void parallelForRange(std::size_t count, std::size_t grain, Body&& body) {
    if (count <= grain) {
        if (count > 0) body(std::size_t{0}, count);
        return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}

}  // namespace rasterpipe
