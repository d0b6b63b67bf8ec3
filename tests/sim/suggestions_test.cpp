// The teacher's second opinion: its items are the critique's (those that touch with the same
// advice joined), each with the reason a person reads off the view, on a track whose geometry
// is known exactly.
#include "sim/suggestions.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/operators.h"
#include "test_util.h"

using namespace scaffold;
using test::lTrack;
using test::op;

namespace {
const sim::Course kCourse{0.0, 40.0, core::CourseId::full()};

// A run along the centreline from arc length s0 at `ds` m per step, `lateral(s)` m to the left
// of it, at speed v, turning at omega.
sim::View run(double s0, double ds, int n, double v, double omega, core::Outcome o, double (*lateral)(double), int support = 0) {
  sim::View view{{}, o, kCourse};
  for (int i = 0; i < n; ++i) {
    const double s = s0 + ds * i;
    const sim::Pose p = lTrack().poseAt(s);
    const double l = lateral ? lateral(s) : 0.0;
    view.steps.push_back({p.x - l * std::sin(p.theta), p.y + l * std::cos(p.theta), p.theta, v, omega, support});
  }
  return view;
}

std::vector<sim::Suggestion> suggest(const sim::View& v) {
  const sim::Teacher teacher(lTrack());
  const auto out = sim::suggestFeedback(teacher, lTrack(), v);
  // The items are the critique's own, in its order, those that touch with the same advice joined.
  const auto items = sim::joinAdjacent(teacher.critique(v));
  EXPECT_EQ(out.size(), items.size());
  for (std::size_t i = 0; i < std::min(out.size(), items.size()); ++i) EXPECT_EQ(out[i].item, items[i]);
  return out;
}
}  // namespace

TEST(Suggestions, LeavingOnTheOutsideOfATurn) {
  // Into the left arc (from s = 20), drifting outwards (to the right) until beyond the
  // collision border (0.45 m) at s = 22.
  const auto out = suggest(run(10, 0.03, 401, 0.9, 1.0, core::Outcome::OffTrack,
                               [](double s) { return s < 20 ? 0.0 : -0.25 * (s - 20); }));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].item.last, 400);
  EXPECT_EQ(out[0].reason, "left the track on the outside of a left turn");
}

TEST(Suggestions, LeavingOnTheInsideOfATurn) {
  const auto out = suggest(run(10, 0.03, 401, 0.9, 0.1, core::Outcome::OffTrack,
                               [](double s) { return s < 20 ? 0.0 : 0.25 * (s - 20); }));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].reason, "left the track on the inside of a left turn");
}

TEST(Suggestions, LeavingAStraight) {
  const auto out = suggest(run(2, 0.03, 200, 0.9, 0.0, core::Outcome::OffTrack, [](double s) { return 0.1 * (s - 2); }));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].reason, "left the track on the left side of a straight");
}

TEST(Suggestions, StoppedAndSlow) {
  auto out = suggest(run(2, 0.0, 100, 0.0, 0.0, core::Outcome::Stopped, nullptr));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].reason, "the robot stopped here");
  // 1 m/s on a straight where the teacher's good speed is 3 m/s.
  out = suggest(run(2, 0.033, 120, 1.0, 0.0, core::Outcome::Success, nullptr));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].reason, "slower than a good speed here: 1.0 m/s where 3.0 m/s would do on a straight");
}

TEST(Suggestions, TooFastOnAStraightAndInATurn) {
  // 3.6 m/s on the first straight (good: 3 m/s), and 3 m/s in the arc (good: sqrt(2 * 3)).
  auto out = suggest(run(2, 0.12, 120, 3.6, 0.0, core::Outcome::Success, nullptr));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].reason, "faster than a good speed here: 3.6 m/s where 3.0 m/s would do on a straight");
  out = suggest(run(20.2, 0.1, 40, 3.0, 1.0, core::Outcome::Success, nullptr));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].reason, "faster than a good speed here: 3.0 m/s where 2.4 m/s would do on a left turn");
}

TEST(Suggestions, ANearMissAndThinData) {
  // A complete run at the good speed that swerves toward the right border (0.4 m off from
  // s = 4 m) and back, on the first straight. The teacher flags the 1 s window heading for the
  // border, steps 0-29 (s = 1.0-3.9 m): closest at s = 3.9, 0.4 * 2.9 / 3 = 0.387 m right of the
  // centreline, 0.45 - 0.387 = 0.063 m from the collision border.
  auto out = suggest(run(1, 0.1, 90, 3.0, 0.0, core::Outcome::Success,
                         [](double s) { return s < 4 ? -0.4 * (s - 1) / 3 : s < 7 ? -0.4 : 0.0; }));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].item.first, 0);
  EXPECT_EQ(out[0].item.last, 29);
  EXPECT_EQ(out[0].reason, "drifted toward the right border of a straight (the robot's edge 0.06 m from it)");
  // Well driven where every step shows thin data (support level 3 of 3): credit, both windows
  // as one segment.
  out = suggest(run(1, 0.1, 60, 3.0, 0.0, core::Outcome::Success, nullptr, 3));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].item.credit);
  EXPECT_EQ(out[0].reason, "no fault here, but 60 of 60 steps show thin data (orange or red): credit adds them as driven");
}

TEST(Suggestions, WindowsSideBySideWithTheSameAdviceAreOneSuggestion) {
  const core::FeedbackItem credit{60, 89, true, -1, -1};
  // Touching with the same advice: one segment in the first one's place, in any order.
  EXPECT_EQ(sim::joinAdjacent({op(30, 59, 7, "tighten"), op(0, 29, 7, "tighten")}),
            (std::vector<core::FeedbackItem>{op(0, 59, 7, "tighten")}));
  // Three in a chain (the middle one listed last) become one.
  EXPECT_EQ(sim::joinAdjacent({op(0, 29, 3, "inc"), op(60, 89, 3, "inc"), op(30, 59, 3, "inc")}),
            (std::vector<core::FeedbackItem>{op(0, 89, 3, "inc")}));
  EXPECT_EQ(sim::joinAdjacent({core::FeedbackItem{30, 59, true, -1, -1}, credit}),
            (std::vector<core::FeedbackItem>{core::FeedbackItem{30, 89, true, -1, -1}}));
  // Other advice, another parameter, credit beside advice, or a gap of one step: kept apart.
  const std::vector<std::vector<core::FeedbackItem>> apart = {
      {op(0, 29, 7, "tighten"), op(30, 59, 0, "cw")},
      {op(0, 29, 7, "tighten"), op(30, 59, 7, "loosen")},
      {op(30, 59, 3, "inc"), credit},
      {op(0, 29, 3, "inc"), op(31, 60, 3, "inc")},
  };
  for (const auto& items : apart) EXPECT_EQ(sim::joinAdjacent(items), items);
}

TEST(Suggestions, NothingToSayOnAGoodRun) {
  EXPECT_TRUE(suggest(run(1, 0.1, 90, 3.0, 0.0, core::Outcome::Success, nullptr)).empty());
}

// The teacher's check of the feedback before a run, read off the history as the window shows
// it: on the 40 m course (the line is 2 m, 5 %, short of the weakest of the 5 runs before the
// answered one), five runs that reached 30 m, one answered on the stretch at 10-12 m, then a
// run that left the track at 11 m: that feedback would be taken back; a failure at 20 m, far
// from it, or a demonstration or a run on another course in between, say nothing about it.
TEST(Suggestions, FeedbackThatBrokeWhatWorkedIsNamedForTakingBack) {
  const sim::Teacher teacher(lTrack());
  auto practice = [](int id, double reached, core::Outcome o, const core::CourseId& c = core::CourseId::full()) {
    core::RunRecord r;
    r.id = id, r.kind = core::RunKind::Practice, r.course = c, r.outcome = o;
    for (int i = 0; i <= 30; ++i) r.trace.push_back({}), r.trace.back().progress = reached * i / 30;
    return r;
  };
  core::History h;
  for (int id = 1; id <= 5; ++id) h.runs.push_back(practice(id, 30, core::Outcome::OffTrack));
  h.runs.push_back(practice(6, 30, core::Outcome::OffTrack));
  h.runs.back().feedback.push_back({{10, 12, false, 0, 0}, {}, false, ""});  // steps 10-12: 10-12 m
  h.runs.push_back(practice(7, 0, core::Outcome::OffTrack));
  h.runs.push_back(practice(8, 11, core::Outcome::OffTrack));
  EXPECT_EQ(sim::feedbackToTakeBack(teacher, kCourse, h, h.runs[6]), nullptr);  // run 7: 0 m, far before it
  const core::RunRecord* back = sim::feedbackToTakeBack(teacher, kCourse, h, h.runs[7]);
  EXPECT_EQ(back, nullptr);  // run 8 is judged against run 7's answer, and run 7 had none
  h.runs.erase(h.runs.begin() + 6);  // now run 8 comes right after the answered run 6
  back = sim::feedbackToTakeBack(teacher, kCourse, h, h.runs[6]);
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(back->id, 6);
  h.runs[6] = practice(8, 20, core::Outcome::OffTrack);
  EXPECT_EQ(sim::feedbackToTakeBack(teacher, kCourse, h, h.runs[6]), nullptr);
  h.runs[6] = practice(8, 11, core::Outcome::Aborted);  // ended by the person: not a failure
  EXPECT_EQ(sim::feedbackToTakeBack(teacher, kCourse, h, h.runs[6]), nullptr);
  // Runs of other kinds and on other courses are not part of this course's practice.
  h.runs[6] = practice(8, 11, core::Outcome::OffTrack);
  core::RunRecord demo = practice(9, 40, core::Outcome::Success);
  demo.kind = core::RunKind::Demo;
  h.runs.insert(h.runs.begin() + 6, demo);
  h.runs.insert(h.runs.begin() + 6, practice(10, 5, core::Outcome::OffTrack, core::CourseId::region("left")));
  back = sim::feedbackToTakeBack(teacher, kCourse, h, h.runs[8]);
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(back->id, 6);
}
