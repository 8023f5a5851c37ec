// parallel_for (simulation/parallel.h): every job once, and a job's exception reaches the caller
// without leaving a worker hanging.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "aerobat/simulation/parallel.h"

namespace aerobat::simulation {
namespace {

// A hang would otherwise stop the whole test binary: each call runs on its own thread and the test
// waits at most this long. 30 s is far beyond the microseconds these jobs take, even on a loaded
// two-core machine.
constexpr auto kHangTimeout = std::chrono::seconds(30);

/// Runs `call` on a detached thread; true if it finished within kHangTimeout. The shared state keeps
/// everything the thread touches alive if it never returns.
template <typename Call>
bool finishes(Call call) {
  auto done = std::make_shared<std::promise<void>>();
  std::future<void> finished = done->get_future();
  std::thread([done, call]() mutable {
    call();
    done->set_value();
  }).detach();
  return finished.wait_for(kHangTimeout) == std::future_status::ready;
}

TEST(ParallelFor, RunsEveryJobExactlyOnceOnAnyThreadCount) {
  for (unsigned threads : {1u, 2u, 4u, 16u}) {
    constexpr std::size_t kJobs = 1000;
    auto runs = std::make_shared<std::vector<std::atomic<int>>>(kJobs);
    ASSERT_TRUE(finishes([runs, threads] { parallel_for(kJobs, threads, [runs](std::size_t i) { ++(*runs)[i]; }); }));
    for (std::size_t i = 0; i < kJobs; ++i) ASSERT_EQ((*runs)[i].load(), 1) << "job " << i << " on " << threads << " threads";
  }
}

TEST(ParallelFor, AJobsExceptionReachesTheCallerWithItsMessage) {
  for (unsigned threads : {1u, 2u, 4u}) {
    auto caught = std::make_shared<std::string>();
    ASSERT_TRUE(finishes([caught, threads] {
      try {
        parallel_for(200, threads, [](std::size_t i) {
          if (i == 37) throw std::runtime_error("job 37 failed");
        });
      } catch (const std::runtime_error& e) {
        *caught = e.what();
      }
    })) << "parallel_for hung after a job threw, on " << threads << " threads";
    EXPECT_EQ(*caught, "job 37 failed") << threads << " threads";
  }
}

TEST(ParallelFor, OnOneThreadTheJobsAfterTheFailingOneAreSkipped) {
  // One worker takes the indices in order: 0..4 run, 5 throws, and nothing after it starts.
  auto ran = std::make_shared<std::vector<std::size_t>>();
  ASSERT_TRUE(finishes([ran] {
    try {
      parallel_for(50, 1, [ran](std::size_t i) {
        ran->push_back(i);
        if (i == 5) throw std::invalid_argument("five");
      });
    } catch (const std::invalid_argument&) {
    }
  }));
  EXPECT_EQ(*ran, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
}

TEST(ParallelFor, WhenEveryJobThrowsOneExceptionArrivesAndNoWorkerHangs) {
  // Each of four workers throws on its first job: one of the four exceptions is rethrown, the other
  // three are dropped, and the call returns.
  auto count = std::make_shared<std::atomic<int>>(0);
  auto caught = std::make_shared<std::atomic<int>>(0);
  ASSERT_TRUE(finishes([count, caught] {
    try {
      parallel_for(100, 4, [count](std::size_t) {
        ++*count;
        throw std::runtime_error("every job fails");
      });
    } catch (const std::runtime_error&) {
      ++*caught;
    }
  }));
  EXPECT_EQ(caught->load(), 1);
  EXPECT_GE(count->load(), 1);
  EXPECT_LE(count->load(), 4) << "a worker stops at its first failure and the others at their next index";
}

TEST(ParallelFor, ProgressCountsEveryFinishedJobUpToTheTotal) {
  auto seen = std::make_shared<std::vector<std::size_t>>();
  ASSERT_TRUE(finishes([seen] {
    parallel_for(
        64, 4, [](std::size_t) {}, [seen](std::size_t done, std::size_t total) {
          EXPECT_EQ(total, 64u);
          seen->push_back(done);
        });
  }));
  ASSERT_EQ(seen->size(), 64u);
  for (std::size_t i = 0; i < seen->size(); ++i) EXPECT_EQ((*seen)[i], i + 1) << "called under the lock, in order";
}

}  // namespace
}  // namespace aerobat::simulation
