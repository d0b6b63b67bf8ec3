#include "core/dataset.h"

#include <gtest/gtest.h>

using namespace scaffold::core;

TEST(Dataset, RemoveRunAndBreakdown) {
  Dataset d;
  DataPoint p;
  p.z.setZero(), p.a.setZero();
  for (int i = 0; i < 6; ++i) {
    p.origin = i < 3 ? Origin{OriginKind::Demo, -1, -1, i % 2} : Origin{OriginKind::Operator, 7, 1, 5};
    d.points.push_back(p);
  }
  p.origin = {OriginKind::Credit, -1, -1, 5};
  d.points.push_back(p);
  const OriginBreakdown b = breakdown(d);
  EXPECT_EQ(b.demo, 3u);
  EXPECT_EQ(b.credit, 1u);
  EXPECT_EQ(b.op[7], 3u);
  EXPECT_EQ(d.removeRun(OriginKind::Demo, 0), 2u);  // demo points 0 and 2
  EXPECT_EQ(d.size(), 5u);
}

TEST(Limits, ClampToTheRobot) {
  const Limits l;
  EXPECT_EQ(l.clamp(Act(-1, 9)), Act(0, 5));
  EXPECT_EQ(l.clamp(Act(4, -9)), Act(3.5, -5));
}
