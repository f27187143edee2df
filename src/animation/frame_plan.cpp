#include <rasterpipe/animation/frame_plan.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

namespace {

// Frame numbers above this are a typo, not an animation (a year at 240 fps is 7.6e9).
constexpr long kMaxFrame = 100'000'000;

std::optional<long> parseWhole(std::string_view text) {
    long value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < 0) return std::nullopt;
    return value;
}

}  // namespace

FrameRange defaultFrameRange(double endTime, double fps) {
    double last = std::floor(endTime * fps + 1e-9);  // a key at 2 s at 24 fps is frame 48
    return {0, static_cast<long>(std::clamp(last, 0.0, static_cast<double>(kMaxFrame)))};
}

FrameRange parseFrameRange(const std::string& text) {
    std::size_t colon = text.find(':');
    std::optional<long> a, b;
    if (colon != std::string::npos) a = parseWhole(std::string_view(text).substr(0, colon)), b = parseWhole(std::string_view(text).substr(colon + 1));
    if (!a || !b || *b < *a || *b > kMaxFrame) {
        throw InputError("", "--frames", "expected A:B with whole numbers 0 ≤ A ≤ B ≤ " + std::to_string(kMaxFrame) + ", got '" + text + "'");
    }
    return {*a, *b};
}

FrameRange frameRangeForDuration(double seconds, double fps) {
    double count = std::round(seconds * fps);
    if (!(count >= 1) || count > kMaxFrame) {
        throw InputError("", "--duration", "must give from 1 to " + std::to_string(kMaxFrame) + " frames at the frame rate");
    }
    return {0, static_cast<long>(count) - 1};
}

FramePattern::FramePattern(std::string pattern) : pattern_(std::move(pattern)) {
    int conversions = 0;
    std::string literal;
    for (std::size_t i = 0; i < pattern_.size(); ++i) {
        if (pattern_[i] != '%') {
            literal += pattern_[i];
            continue;
        }
        if (i + 1 < pattern_.size() && pattern_[i + 1] == '%') {
            literal += '%';
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        int width = 0;
        if (j < pattern_.size() && pattern_[j] == '0') {
            ++j;
            while (j < pattern_.size() && pattern_[j] >= '0' && pattern_[j] <= '9') width = width * 10 + (pattern_[j++] - '0');
            if (width < 1 || width > 9) throw InputError("", "-o", "expected %d or %0Nd with N from 1 to 9 in '" + pattern_ + "'");
        }
        if (j >= pattern_.size() || pattern_[j] != 'd') {
            throw InputError("", "-o", "the only conversion allowed is %d or %0Nd (%% for a percent sign), in '" + pattern_ + "'");
        }
        if (++conversions > 1) throw InputError("", "-o", "give exactly one frame number (%d or %0Nd) in '" + pattern_ + "'");
        before_ = literal;
        literal.clear();
        width_ = width;
        i = j;
    }
    if (conversions == 0) {
        throw InputError("", "-o", "a frame sequence needs a frame number in its name, e.g. frames/%04d.png (or write one .gif)");
    }
    after_ = literal;
}

std::string FramePattern::fileFor(long frame) const {
    std::string number = std::to_string(frame);
    if (static_cast<int>(number.size()) < width_) number.insert(0, static_cast<std::size_t>(width_) - number.size(), '0');
    return before_ + number + after_;
}

Shard parseShard(const std::string& text) {
    std::size_t slash = text.find('/');
    std::optional<long> i, n;
    if (slash != std::string::npos) i = parseWhole(std::string_view(text).substr(0, slash)), n = parseWhole(std::string_view(text).substr(slash + 1));
    if (!i || !n || *n < 1 || *i >= *n) throw InputError("", "--shard", "expected I/N with 0 ≤ I < N, got '" + text + "'");
    return {*i, *n, "--shard"};
}

std::optional<Shard> shardFromEnvironment(const std::function<const char*(const char*)>& getenv, std::optional<long> shardsOption) {
    auto number = [&](const char* name) -> std::optional<long> {
        const char* value = getenv(name);
        if (!value || !*value) return std::nullopt;
        auto parsed = parseWhole(value);
        if (!parsed) throw InputError("", name, std::string("expected a whole number in the environment, got '") + value + "'");
        return parsed;
    };
    if (auto id = number("SLURM_ARRAY_TASK_ID")) {
        // Slurm numbers array tasks from SLURM_ARRAY_TASK_MIN (0 in `--array=0-3`, but it may
        // be anything); COUNT is the number of tasks.
        long first = number("SLURM_ARRAY_TASK_MIN").value_or(0);
        std::optional<long> count = number("SLURM_ARRAY_TASK_COUNT");
        if (!count) {
            if (auto max = number("SLURM_ARRAY_TASK_MAX")) count = *max - first + 1;
        }
        if (shardsOption) count = *shardsOption;
        if (!count || *count < 1 || *id < first || *id - first >= *count) {
            throw InputError("", "SLURM_ARRAY_TASK_ID", "task " + std::to_string(*id) + " is outside the array (give --shards N for arrays with steps)");
        }
        return Shard{*id - first, *count, "Slurm array"};
    }
    if (auto index = number("JOB_COMPLETION_INDEX")) {
        if (!shardsOption) throw InputError("", "JOB_COMPLETION_INDEX", "a Kubernetes indexed job needs --shards N (its completions)");
        if (*index >= *shardsOption) {
            throw InputError("", "JOB_COMPLETION_INDEX", std::to_string(*index) + " is not below --shards " + std::to_string(*shardsOption));
        }
        return Shard{*index, *shardsOption, "Kubernetes indexed job"};
    }
    return std::nullopt;
}

std::vector<long> framesOfShard(const FrameRange& range, const Shard& shard) {
    std::vector<long> frames;
    for (long f = range.first; f <= range.last; ++f)
        if (f % shard.count == shard.index) frames.push_back(f);
    return frames;
}

}  // namespace rasterpipe
