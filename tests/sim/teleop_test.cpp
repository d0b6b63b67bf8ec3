#include "sim/teleop.h"

#include <gtest/gtest.h>

using namespace scaffold;

TEST(Teleop, KeysStepTargetsAndClamp) {
  sim::Teleop t;
  for (int i = 0; i < 3; ++i) t.press(sim::Key::Up);
  t.press(sim::Key::Left);
  EXPECT_NEAR(t.target()[0], 0.3, 1e-12);
  EXPECT_NEAR(t.target()[1], 0.25, 1e-12);
  t.press(sim::Key::Right);
  t.press(sim::Key::Right);
  EXPECT_NEAR(t.target()[1], -0.25, 1e-12);
  for (int i = 0; i < 100; ++i) t.press(sim::Key::Up);
  EXPECT_EQ(t.target()[0], 3.5);
  t.press(sim::Key::Space);
  EXPECT_EQ(t.target(), core::Act(0, 0));
  t.press(sim::Key::Down);
  EXPECT_EQ(t.target()[0], 0.0);  // no reverse
}
