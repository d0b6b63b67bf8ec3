// runConcurrently and the writer registry: all work done, the first failure rethrown, and with
// a writer installed the calling thread serves it while the others work.
#include "app/figures.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace fig = scaffold::app::figures;

namespace {
// A writer that draws nothing and records which thread served and for how long.
class ServingWriter final : public fig::FigureWriter {
 public:
  void line(const fig::LineChart&, const std::string&, fig::Size) override {}
  void bars(const fig::BarChart&, const std::string&, fig::Size) override {}
  void strips(const fig::StripChart&, const std::string&, fig::Size) override {}
  void selection(const fig::SelectionPanels&, const std::string&, int) override {}
  void serveUntil(const std::function<bool()>& done) override {
    served_on = std::this_thread::get_id();
    while (!done()) std::this_thread::yield();
  }
  std::thread::id served_on;
};
struct Restore {
  ~Restore() { fig::setWriter(nullptr); }
};
}  // namespace

TEST(Figures, NoWriterByDefault) {
  EXPECT_EQ(fig::writer(), nullptr);
  EXPECT_NE(std::string(fig::kNotDrawn).find("figures not drawn: this build has no UI"), std::string::npos);
}

TEST(Figures, RunConcurrentlyWithoutWriterWorksOnTheCallerToo) {
  std::mutex m;
  std::set<std::thread::id> ids;
  std::atomic<int> calls{0};
  fig::runConcurrently(3, [&] {
    ++calls;
    const std::lock_guard<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(ids.size(), 3u);
  EXPECT_TRUE(ids.count(std::this_thread::get_id()));
}

TEST(Figures, RunConcurrentlyWithWriterServesOnTheCaller) {
  ServingWriter w;
  fig::setWriter(&w);
  const Restore restore;
  std::mutex m;
  std::set<std::thread::id> ids;
  fig::runConcurrently(2, [&] {
    const std::lock_guard<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(ids.size(), 2u);
  EXPECT_FALSE(ids.count(std::this_thread::get_id()));  // the caller only served
  EXPECT_EQ(w.served_on, std::this_thread::get_id());
}

TEST(Figures, RunConcurrentlyRethrowsAFailure) {
  std::atomic<int> calls{0};
  EXPECT_THROW(fig::runConcurrently(2,
                                    [&] {
                                      if (++calls == 1) throw std::runtime_error("seed failed");
                                    }),
               std::runtime_error);
  EXPECT_EQ(calls, 2);  // the other still ran to its end
}
