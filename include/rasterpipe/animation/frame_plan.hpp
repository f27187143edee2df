// Which frames `rasterpipe animate` renders, at what times, into which files, and which of
// them this process renders when the work is spread over several (docs/distributed.md).
//
// Implements:
//  * frame ranges: --frames A:B (inclusive), --duration S (frames 0 … round(S·fps) − 1), or by
//    default 0 … floor(end · fps) so that the last key is the last frame when it falls on one;
//    frame f is at time f / fps.
//  * output names from a printf-style pattern with one %d / %0Nd ("frames/%04d.png"), checked
//    so that two frames can never share a name.
//  * shards: shard I of N renders the frames with f mod N = I, from --shard I/N or from the
//    environment of the scheduler that started the process: a Slurm job array
//    (SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT, or with SLURM_ARRAY_TASK_MIN/MAX),
//    a Kubernetes Indexed Job (JOB_COMPLETION_INDEX, with the completions given as --shards N).
// Does not implement: rendering (src/cli/command_animate.cpp).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rasterpipe {

struct FrameRange {
    long first = 0, last = 0;  // inclusive
};

// The frames of an animation ending at `endTime` seconds (SceneAnimation::endTime) at `fps`.
FrameRange defaultFrameRange(double endTime, double fps);
// --frames A:B; throws InputError naming "--frames".
FrameRange parseFrameRange(const std::string& text);
// --duration S at fps; throws InputError naming "--duration" unless it makes at least one frame.
FrameRange frameRangeForDuration(double seconds, double fps);

// A validated output pattern: exactly one integer conversion %d or %0Nd (N ≤ 9); "%%" is a
// literal percent sign. Throws InputError naming "-o".
class FramePattern {
public:
    explicit FramePattern(std::string pattern);
    std::string fileFor(long frame) const;
    const std::string& text() const { return pattern_; }

private:
    std::string pattern_, before_, after_;
    int width_ = 0;
};

struct Shard {
    long index = 0, count = 1;  // this process renders frames f with f mod count = index
    std::string source;         // "--shard", "Slurm array", "Kubernetes indexed job", "" (all)
};

// --shard I/N; throws InputError naming "--shard".
Shard parseShard(const std::string& text);

// The shard from the environment (`getenv`), or none. `shardsOption` is --shards N (for
// Kubernetes, whose index variable does not say the count). Throws InputError when the
// variables are inconsistent (an index outside its count).
std::optional<Shard> shardFromEnvironment(const std::function<const char*(const char*)>& getenv,
                                          std::optional<long> shardsOption);

// The frames of `range` that `shard` renders, in order.
std::vector<long> framesOfShard(const FrameRange& range, const Shard& shard);

}  // namespace rasterpipe
