// The frame loop of `rasterpipe bench` and of the llvmpipe comparator (bench/llvmpipe_bench.cpp),
// and the one line both print, so that the two measure the same thing and scripts parse
// either the same way (bench/compare-with-llvmpipe).
//
// Implements: one warm-up frame that is not counted (first-touch page faults, worker threads
// starting, cold caches), then N frames each timed on the steady clock; the median and the
// minimum; the line `frames=N ms_per_frame_median=X ms_per_frame_min=Y triangles=T
// pixels=WxH threads=T backend=B load_ms=L` (keys in this order, times in ms, 3 decimals).
// Does not implement: statistics beyond median and minimum, or any judgement of the numbers.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "arguments.hpp"

namespace rasterpipe::cli {

// The words both benchmarks take: the scene's (SceneArguments) and --frames N. (--threads
// means oneTBB's limit to one and LP_NUM_THREADS to the other: each parses its own.)
struct BenchArguments {
    static constexpr int kDefaultFrames = 10;
    SceneArguments scene;
    int frames = kDefaultFrames;   // timed, after the warm-up frame
};

// Adds BenchArguments' options (addSceneOptions and --frames N) to `command`.
void addBenchOptions(CLI::App& command, BenchArguments& bench);

// Milliseconds on the steady clock since `start`.
double millisecondsSince(std::chrono::steady_clock::time_point start);

// Calls `frame` frames + 1 times and returns the times of all but the first, in milliseconds.
std::vector<double> timeFrames(int frames, const std::function<void()>& frame);

struct BenchReport {
    std::vector<double> frameMs;   // at least one
    std::uint64_t triangles = 0;   // submitted per frame
    int width = 0, height = 0;
    int threads = 0;               // the threads the renderer was allowed
    std::string backend;           // tiled, reference, llvmpipe
    double loadMs = 0;             // loading the scene file
};

// The line, with its newline.
std::string formatBenchReport(const BenchReport& report);

// The median of a non-empty list: the mean of the two middle values for an even count.
double median(std::vector<double> values);

}  // namespace rasterpipe::cli
