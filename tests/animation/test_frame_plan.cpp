// Frame ranges, output patterns and shards of `rasterpipe animate` (frame_plan.hpp).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include <rasterpipe/animation/frame_plan.hpp>
#include <rasterpipe/io/input_error.hpp>

using namespace rasterpipe;

TEST(FramePlan, RangesAndPatterns) {
    FrameRange r = defaultFrameRange(2.0, 24);
    EXPECT_EQ(r.first, 0);
    EXPECT_EQ(r.last, 48);  // the key at 2 s is frame 48
    EXPECT_EQ(defaultFrameRange(0, 24).last, 0);
    EXPECT_EQ(frameRangeForDuration(1.0, 30).last, 29);
    EXPECT_EQ(parseFrameRange("3:7").first, 3);
    EXPECT_EQ(parseFrameRange("3:7").last, 7);
    EXPECT_THROW(parseFrameRange("7:3"), InputError);
    EXPECT_THROW(parseFrameRange("3"), InputError);
    EXPECT_EQ(FramePattern("out/%04d.png").fileFor(7), "out/0007.png");
    EXPECT_EQ(FramePattern("f%d_100%%.png").fileFor(12345), "f12345_100%.png");
    EXPECT_THROW(FramePattern("f.png"), InputError);
    EXPECT_THROW(FramePattern("%d%d.png"), InputError);
    EXPECT_THROW(FramePattern("%s.png"), InputError);
}

TEST(FramePlan, ShardsCoverEveryFrameOnce) {
    FrameRange range{0, 100};
    std::map<long, int> seen;
    for (long i = 0; i < 7; ++i)
        for (long f : framesOfShard(range, Shard{i, 7, ""})) ++seen[f];
    EXPECT_EQ(seen.size(), 101u);
    for (const auto& [frame, times] : seen) EXPECT_EQ(times, 1) << frame;
    EXPECT_EQ(parseShard("2/5").index, 2);
    EXPECT_THROW(parseShard("5/5"), InputError);
}

TEST(FramePlan, ShardFromTheEnvironment) {
    std::map<std::string, std::string> env;
    auto get = [&](const char* name) -> const char* {
        auto it = env.find(name);
        return it == env.end() ? nullptr : it->second.c_str();
    };
    EXPECT_FALSE(shardFromEnvironment(get, std::nullopt));
    env = {{"SLURM_ARRAY_TASK_ID", "12"}, {"SLURM_ARRAY_TASK_MIN", "10"}, {"SLURM_ARRAY_TASK_MAX", "13"}};
    auto s = shardFromEnvironment(get, std::nullopt);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->index, 2);
    EXPECT_EQ(s->count, 4);
    env = {{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
    EXPECT_EQ(shardFromEnvironment(get, std::nullopt)->index, 3);
    env = {{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
    EXPECT_THROW(shardFromEnvironment(get, std::nullopt), InputError);
    env = {{"JOB_COMPLETION_INDEX", "1"}};
    EXPECT_THROW(shardFromEnvironment(get, std::nullopt), InputError);  // needs --shards
    EXPECT_EQ(shardFromEnvironment(get, 3)->index, 1);
    EXPECT_EQ(shardFromEnvironment(get, 3)->count, 3);
}
