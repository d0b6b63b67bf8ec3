// The tape of learners after each practice run (sim/learner_tape.h): every record reads back
// exactly as it was recorded, whether later records only appended points or changed some
// (an answer taken back, then other points in their places), and rebuilding restores the
// recorded bandwidths.
#include "sim/learner_tape.h"

#include <gtest/gtest.h>

using namespace scaffold;

namespace {
// A point whose observation and action name it: z = (i, tag, 0...), a = (tag, i).
core::DataPoint point(int i, int tag) {
  core::DataPoint p;
  p.z = core::Obs::Zero(), p.z(0) = i, p.z(1) = tag;
  p.a = core::Act(tag, i);
  return p;
}
// Points i = from..to-1 with the tag.
std::vector<core::DataPoint> points(int from, int to, int tag) {
  std::vector<core::DataPoint> out;
  for (int i = from; i < to; ++i) out.push_back(point(i, tag));
  return out;
}
core::Learner learner() { return core::Learner({"left", "straight", "right"}, core::LearnerConfig{}); }
void set(core::Learner& l, int j, std::vector<core::DataPoint> pts) {
  core::Dataset d;
  d.points = std::move(pts);
  l.setDataset(j, std::move(d));
}
std::vector<core::DataPoint> cat(std::vector<core::DataPoint> a, const std::vector<core::DataPoint>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
}  // namespace

TEST(LearnerTape, RecordsReadBackAsRecordedThroughAppendsAndTakeBacks) {
  core::Learner l = learner();
  sim::LearnerTape tape;
  std::vector<std::vector<core::DataPoint>> want;  // dataset 1 at each record
  auto record = [&](std::vector<core::DataPoint> pts) {
    set(l, 1, pts);
    tape.record(l);
    want.push_back(std::move(pts));
  };
  record(points(0, 10, 0));                            // 0: ten points
  record(cat(points(0, 10, 0), points(10, 15, 1)));    // 1: an answer appends five
  record(cat(points(0, 10, 0), points(10, 13, 2)));    // 2: taken back, three others in their place
  record(cat(points(0, 10, 0), points(10, 20, 2)));    // 3: appended
  record(points(0, 8, 0));                             // 4: cut below every earlier record's length
  record(cat(points(0, 8, 0), points(8, 30, 3)));      // 5: and grown past them
  ASSERT_EQ(tape.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_EQ(tape.dataset(k, 1).points, want[k]) << "record " << k;
  // The other datasets were empty at every record.
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_TRUE(tape.dataset(k, 0).points.empty());
}

TEST(LearnerTape, RebuildRestoresTheRecordedDatasetsAndBandwidths) {
  core::Learner l = learner();
  sim::LearnerTape tape;
  set(l, 0, points(0, 40, 0));
  core::BandwidthState early;
  early.s.setConstant(2.0), early.tuned_at = 40, early.fixed = true;
  l.setBandwidth(0, early);
  tape.record(l);
  set(l, 0, points(0, 60, 1));  // every point changed
  core::BandwidthState late = early;
  late.s.setConstant(5.0), late.tuned_at = 60;
  l.setBandwidth(0, late);
  tape.record(l);
  const core::Learner first = tape.rebuild(l, 0), second = tape.rebuild(l, 1);
  EXPECT_EQ(first.dataset(0).points, points(0, 40, 0));
  EXPECT_EQ(first.bandwidth(0), early);
  EXPECT_EQ(second.dataset(0).points, points(0, 60, 1));
  EXPECT_EQ(second.bandwidth(0), late);
  EXPECT_THROW(static_cast<void>(tape.rebuild(l, 2)), std::out_of_range);
}
