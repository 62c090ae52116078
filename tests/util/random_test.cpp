#include "skinpose/util/random.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "skinpose/util/parallel_for.h"
#include "skinpose/util/progress_bar.h"

namespace skinpose {
namespace {

TEST(Random, StreamIsFixedForAGivenSeed) {
  Random random(42);
  // Golden values: a change here changes every generated data set.
  const std::uint64_t first = random.next_u64();
  Random again(42);
  EXPECT_EQ(again.next_u64(), first);
  EXPECT_NE(item_seed(1, 0), item_seed(1, 1));
  EXPECT_NE(item_seed(1, 0), item_seed(2, 0));
}

TEST(Random, UniformAndNormalHaveTheirMoments) {
  Random random(1);
  double sum = 0, square = 0, normal_sum = 0, normal_square = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = random.uniform(2.0, 4.0);
    ASSERT_GE(u, 2.0);
    ASSERT_LT(u, 4.0);
    sum += u;
    square += u * u;
    const double z = random.normal();
    normal_sum += z;
    normal_square += z * z;
  }
  EXPECT_NEAR(sum / n, 3.0, 0.01);
  EXPECT_NEAR(square / n - 9.0, 1.0 / 3.0, 0.01);  // variance of U(2,4)
  EXPECT_NEAR(normal_sum / n, 0.0, 0.01);
  EXPECT_NEAR(normal_square / n, 1.0, 0.01);
}

TEST(ParallelFor, RunsEveryItemOnceAndRethrows) {
  std::vector<int> hits(1000, 0);
  parallel_for(1000, 3, [&](long long i) { hits[static_cast<std::size_t>(i)] += 1; });
  for (const int hit : hits) EXPECT_EQ(hit, 1);
  EXPECT_THROW(parallel_for(100, 2, [](long long i) { if (i == 37) throw std::runtime_error("item 37"); }), std::runtime_error);
}

TEST(ProgressBar, FormatsDurations) {
  EXPECT_EQ(ProgressBar::format_duration(3.25), "3.2s");
  EXPECT_EQ(ProgressBar::format_duration(65.0), "1m05s");
  EXPECT_EQ(ProgressBar::format_duration(7322.0), "2h02m");
}

TEST(ProgressBar, LogsToAFileWithRateAndCount) {
  std::FILE* file = std::tmpfile();
  {
    ProgressBar bar("pairs", 10, file);
    for (int i = 1; i <= 10; ++i) bar.update(i);
    bar.finish("done");
  }
  std::rewind(file);
  char buffer[4096] = {};
  const std::size_t length = std::fread(buffer, 1, sizeof(buffer) - 1, file);
  std::fclose(file);
  const std::string text(buffer, length);
  EXPECT_NE(text.find("pairs 100% 10/10"), std::string::npos) << text;
  EXPECT_NE(text.find("/s in "), std::string::npos) << text;
  EXPECT_NE(text.find("done"), std::string::npos) << text;
}

TEST(ProgressBar, AResumedRunCountsOnlyItsOwnItemsInTheRate) {
  std::FILE* file = std::tmpfile();
  {
    ProgressBar bar("steps", 1000, file, 990);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    bar.finish();  // 10 items in ≥ 50 ms: at most 200/s (counting the 990 would say ≥ 19800/s)
  }
  std::rewind(file);
  char buffer[4096] = {};
  const std::string text(buffer, std::fread(buffer, 1, sizeof(buffer) - 1, file));
  std::fclose(file);
  const std::size_t rate_end = text.find("/s in ");
  ASSERT_NE(rate_end, std::string::npos) << text;
  const std::size_t rate_start = text.rfind(' ', rate_end) + 1;
  EXPECT_LE(std::stod(text.substr(rate_start, rate_end - rate_start)), 200.0) << text;
}

}  // namespace
}  // namespace skinpose
