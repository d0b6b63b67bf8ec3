#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

using namespace scaffold::core;

TEST(Parallel, ResolveThreadsKeepsAPositiveCountAndOtherwiseTakesTheHardware) {
  EXPECT_EQ(resolveThreads(3), 3);
  const unsigned h = std::thread::hardware_concurrency();
  EXPECT_EQ(resolveThreads(0), h == 0 ? 1 : static_cast<int>(h));
  EXPECT_EQ(resolveThreads(-2), resolveThreads(0));
}

TEST(Parallel, ChunksAreContiguousAndTheirBoundsDoNotDependOnScheduling) {
  // 10 items in 3 parts: [0, 3), [3, 6), [6, 10) (n t / parts, rounded down).
  std::mutex m;
  std::set<std::pair<std::size_t, std::size_t>> seen;
  parallelChunks(10, 3, [&](std::size_t b, std::size_t e) {
    const std::lock_guard<std::mutex> lock(m);
    seen.insert({b, e});
  });
  EXPECT_EQ(seen, (std::set<std::pair<std::size_t, std::size_t>>{{0, 3}, {3, 6}, {6, 10}}));
  // Never more parts than items; an empty range is one empty call.
  seen.clear();
  parallelChunks(2, 8, [&](std::size_t b, std::size_t e) {
    const std::lock_guard<std::mutex> lock(m);
    seen.insert({b, e});
  });
  EXPECT_EQ(seen, (std::set<std::pair<std::size_t, std::size_t>>{{0, 1}, {1, 2}}));
  int calls = 0;
  parallelChunks(0, 4, [&](std::size_t b, std::size_t e) {
    ++calls;
    EXPECT_EQ(b, 0u);
    EXPECT_EQ(e, 0u);
  });
  EXPECT_EQ(calls, 1);
}

TEST(Parallel, EachIndexRunsExactlyOnce) {
  for (int threads : {1, 2, 7}) {
    std::vector<std::atomic<int>> hits(1000);
    parallelEach(hits.size(), threads, [&](std::size_t i) { ++hits[i]; });
    for (std::size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i].load(), 1) << "index " << i << ", threads " << threads;
  }
  int calls = 0;
  parallelEach(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(Parallel, AnExceptionInAWorkerReachesTheCaller) {
  // Thrown on a thread other than the caller's (chunk 1 of 2): outside this helper a
  // std::thread that throws ends the process.
  EXPECT_THROW(parallelChunks(100, 2,
                              [](std::size_t b, std::size_t) {
                                if (b > 0) throw std::runtime_error("chunk");
                              }),
               std::runtime_error);
  // Every chunk still ran; the lowest chunk's exception wins.
  std::atomic<int> ran{0};
  try {
    parallelChunks(4, 4, [&](std::size_t b, std::size_t) {
      ++ran;
      if (b >= 2) throw std::out_of_range(std::to_string(b));
    });
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "2");
  }
  EXPECT_EQ(ran.load(), 4);
}

TEST(Parallel, AfterAThrowTheOtherThreadsTakeNoNewIndex) {
  // Each piece takes about a microsecond, so the 2,000,000 would take seconds; once one throws
  // the other thread ends within the pieces it takes while the exception unwinds. That is
  // microseconds, but the first exception a process throws also loads the unwinder's tables
  // (about a millisecond) and a busy machine can suspend the throwing thread for longer: the
  // bound allows a quarter of the pieces, which only a missing stop reaches.
  try {
    throw std::runtime_error("warm up the unwinder");
  } catch (const std::runtime_error&) {
  }
  const auto work = [] {
    volatile double x = 0;
    for (int k = 0; k < 300; ++k) x = x + 1;
  };
  constexpr std::size_t kPieces = 2'000'000;
  std::atomic<std::size_t> after{0};
  std::atomic<bool> thrown{false};
  EXPECT_THROW(parallelEach(kPieces, 2,
                            [&](std::size_t i) {
                              if (thrown) ++after;
                              if (i == 10) {
                                thrown = true;
                                throw std::runtime_error("stop");
                              }
                              work();
                            }),
               std::runtime_error);
  EXPECT_LT(after.load(), kPieces / 4);
}
