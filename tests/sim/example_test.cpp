// The example session: what the scripted teacher's short session holds, deterministically,
// at a small size and at the default one that the build ships.
#include "sim/example.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/session.h"
#include "sim/teaching.h"

using namespace scaffold;

namespace {
const sim::Track& paper() {
  static const sim::Track t = sim::Track::load(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json");
  return t;
}

// Runs of a kind on a course ("full" or a region), and how many of them got feedback.
std::pair<int, int> count(const std::vector<core::RunRecord>& runs, core::RunKind kind, const std::string& course) {
  int n = 0, answered = 0;
  for (const auto& r : runs)
    if (r.kind == kind && r.course.name() == course) ++n, answered += !r.feedback.empty();
  return {n, answered};
}

void expectShape(const core::Session& s, const sim::ExampleConfig& c) {
  for (const std::string region : {"left", "straight", "right"}) {
    EXPECT_EQ(count(s.history, core::RunKind::Demo, region).first, c.demos) << region;
    EXPECT_EQ(count(s.history, core::RunKind::Practice, region).first, c.region_runs) << region;
  }
  EXPECT_EQ(count(s.history, core::RunKind::Practice, "full").first, c.full_runs + 1);
  // Demonstrations first, then the regions' practice, then the full track; the last run
  // is a full-track practice run with no feedback yet, with its full trace (feedback needs it).
  ASSERT_FALSE(s.history.empty());
  const core::RunRecord& last = s.history.back();
  EXPECT_EQ(last.kind, core::RunKind::Practice);
  EXPECT_TRUE(last.course.isFull());
  EXPECT_TRUE(last.feedback.empty());
  EXPECT_TRUE(last.full_trace);
  EXPECT_EQ(s.phase, 2);
  for (std::size_t i = 1; i < s.history.size(); ++i) EXPECT_LT(s.history[i - 1].id, s.history[i].id);
}
}  // namespace

TEST(Example, TheTeacherDemonstratesPractisesAndLeavesTheLastRun) {
  sim::ExampleConfig c;
  c.demos = 1, c.region_runs = 1, c.full_runs = 1;
  const core::Session s = sim::teachExample(paper(), "resources/tracks/paper.json", c);
  expectShape(s, c);
  EXPECT_EQ(s.track_file, "resources/tracks/paper.json");  // no machine's path in the file
  // The answered runs got exactly the teacher's critique of what they showed.
  auto t = std::make_unique<sim::Arena>(paper());
  const sim::Teacher teacher(paper());
  for (const auto& r : s.history) {
    // (older runs keep only their path: the speeds the teacher saw are gone)
    if (r.kind != core::RunKind::Practice || &r == &s.history.back() || !r.full_trace) continue;
    const auto items = teacher.critique(sim::viewOf(r.trace, r.outcome, t->course(r.course)));
    ASSERT_EQ(r.feedback.size(), items.size()) << "run " << r.id;
    for (std::size_t i = 0; i < items.size(); ++i) EXPECT_EQ(r.feedback[i].item, items[i]);
  }
  // Same seed, same bytes.
  EXPECT_EQ(core::sessionToText(sim::teachExample(paper(), "resources/tracks/paper.json", c)), core::sessionToText(s));
  c.seed = 2;
  EXPECT_NE(core::sessionToText(sim::teachExample(paper(), "resources/tracks/paper.json", c)), core::sessionToText(s));
}

TEST(Example, WithoutRegionPracticeTheFullTrackStillRuns) {
  sim::ExampleConfig c;
  c.demos = 1, c.region_runs = 0, c.full_runs = 1;
  const core::Session s = sim::teachExample(paper(), "resources/tracks/paper.json", c);
  expectShape(s, c);
  EXPECT_EQ(s.history.size(), 5u);  // 3 demonstrations, 1 answered and 1 open full-track run
  for (const auto& r : s.history) EXPECT_TRUE(r.full_trace) << "run " << r.id;  // keep_full_traces 5
}

TEST(Example, TheDefaultExampleHasItsShapeAndOpens) {
  std::vector<std::string> said;
  const core::Session s = sim::teachExample(paper(), "resources/tracks/paper.json", {},
                                            [&](const std::string& line) { said.push_back(line); });
  expectShape(s, sim::ExampleConfig{});
  // Its progress lines count items in words: "1 feedback item", "0 feedback items".
  ASSERT_EQ(said.size(), s.history.size());  // a line per run
  const auto endsWith = [](const std::string& a, const std::string& b) {
    return a.size() >= b.size() && a.compare(a.size() - b.size(), b.size(), b) == 0;
  };
  int singular = 0;
  for (const std::string& line : said) {
    EXPECT_FALSE(endsWith(line, " 1 feedback items")) << line;
    singular += endsWith(line, ", 1 feedback item");
  }
  EXPECT_GT(singular, 0);
  // It opens as a teaching session, its policies derivable.
  const std::string path = ::testing::TempDir() + "scaffold_example_test.json";
  core::saveSession(path, s);
  EXPECT_NO_THROW(sim::Teaching::open(path));
}

// A session made to be exported whole keeps every run's full trace, the demonstrations'
// included; by default only the newest 5 runs keep theirs.
TEST(Example, KeepsAsManyFullTracesAsAsked) {
  sim::ExampleConfig c;
  c.demos = 1, c.region_runs = 1, c.full_runs = 1;  // 3 + 3 + 2 runs
  const auto withTrace = [](const core::Session& s) {
    return std::count_if(s.history.begin(), s.history.end(), [](const core::RunRecord& r) { return r.full_trace; });
  };
  const core::Session fewer = sim::teachExample(paper(), "resources/tracks/paper.json", c);
  ASSERT_EQ(fewer.history.size(), 8u);
  EXPECT_EQ(withTrace(fewer), 5);
  EXPECT_FALSE(fewer.history.front().full_trace);  // a demonstration
  c.keep_full_traces = 1'000'000;
  const core::Session all = sim::teachExample(paper(), "resources/tracks/paper.json", c);
  EXPECT_EQ(withTrace(all), 8);
  EXPECT_EQ(all.keep_full_traces, 1'000'000);  // the session's setting, as reproduce writes it
  // The same teaching: only the traces kept differ.
  ASSERT_EQ(all.history.size(), fewer.history.size());
  for (std::size_t i = 0; i < all.history.size(); ++i) {
    EXPECT_EQ(all.history[i].id, fewer.history[i].id);
    EXPECT_EQ(all.history[i].completion, fewer.history[i].completion);
  }
  EXPECT_EQ(all.datasets, fewer.datasets);
}
