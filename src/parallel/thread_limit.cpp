#include <rasterpipe/parallel/thread_limit.hpp>

#include <tbb/global_control.h>
#include <tbb/info.h>

namespace rasterpipe {

int availableThreads() {
    int n = tbb::info::default_concurrency();
    return n > 0 ? n : 1;
}

struct ThreadLimit::Control {
    tbb::global_control control;
    explicit Control(int threads)
        : control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads)) {}
};

ThreadLimit::ThreadLimit(int threads)
    : control_(std::make_unique<Control>(threads > 0 ? threads : availableThreads())),
      threads_(threads > 0 ? threads : availableThreads()) {}

ThreadLimit::~ThreadLimit() = default;

}  // namespace rasterpipe
