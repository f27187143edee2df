// How many threads rasterpipe may use (`--threads N` on every rendering command).
//
// Implements: a scoped limit on the worker threads of oneTBB, which runs every parallel
// loop of the front end and the tiled back end; while a ThreadLimit lives, no parallel loop
// in the process uses more than `threads` threads (the calling thread included).
// Does not implement: pinning threads to cores, or separate limits per stage.
#pragma once

#include <memory>

namespace rasterpipe {

// The number of hardware threads this process may run on (at least 1).
int availableThreads();

class ThreadLimit {
public:
    // threads ≥ 1; 0 means availableThreads().
    explicit ThreadLimit(int threads);
    ~ThreadLimit();
    ThreadLimit(const ThreadLimit&) = delete;
    ThreadLimit& operator=(const ThreadLimit&) = delete;

    int threads() const { return threads_; }

private:
    struct Control;
    std::unique_ptr<Control> control_;
    int threads_;
};

}  // namespace rasterpipe
