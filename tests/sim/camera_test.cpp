#include "sim/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_util.h"

using namespace scaffold;

TEST(Camera, PointsLieInsideFieldOfViewAndRange) {
  const sim::Track& t = test::paperTrack();
  const sim::Camera cam(t);
  sim::Rng rng(3);
  for (double s : {1.0, 6.0, 14.0, 22.0, 30.0, 50.0}) {
    const sim::Pose p = t.poseAt(s);
    const sim::CameraFrame f = cam.capture(p, rng);
    ASSERT_GT(f.ground.size(), 40u) << "s = " << s;
    for (const auto& g : f.ground) {
      EXPECT_LE(std::hypot(g.x, g.y), 5.0 + 1e-9);
      EXPECT_LE(std::abs(std::atan2(g.y, g.x)), 65.0 * std::numbers::pi / 180 + 1e-9);
    }
    for (const auto& px : f.pixels) {
      EXPECT_GE(px.x, 0);
      EXPECT_LT(px.x, cam.config().width);
      EXPECT_GE(px.y, 0);
      EXPECT_LT(px.y, cam.config().height);
    }
  }
}

TEST(Camera, BackProjectedPixelsLieOnTheBorders) {
  const sim::Track& t = test::paperTrack();
  sim::CameraConfig cfg;
  cfg.noise_sd = 0;
  const sim::Camera cam(t, cfg);
  sim::Rng rng(3);
  const sim::Pose p = t.poseAt(49.0);  // on the long straight, heading west
  const sim::CameraFrame f = cam.capture(p, rng);
  ASSERT_FALSE(f.ground.empty());
  for (std::size_t i = 0; i < f.ground.size(); ++i) {
    // On a straight centred pose the borders are the lines y = +/-0.75 in the robot frame;
    // pixel quantisation grows with distance (under 0.2 m at 5 m for 320 px over 130 deg).
    const double y = f.side[i] == sim::BorderSide::Left ? 0.75 : -0.75;
    EXPECT_NEAR(f.ground[i].y, y, 0.04 + 0.03 * f.ground[i].x) << f.ground[i].x;
  }
}

TEST(Camera, HomographyRoundTrip) {
  const sim::Camera cam(test::paperTrack());
  const cv::Vec3d px = cam.groundToImage() * cv::Vec3d(2.0, 0.5, 1.0);
  const cv::Vec3d g = cam.imageToGround() * px;
  EXPECT_NEAR(g[0] / g[2], 2.0, 1e-9);
  EXPECT_NEAR(g[1] / g[2], 0.5, 1e-9);
  // Forward on the ground is up in the image, left is left.
  const cv::Vec3d near = cam.groundToImage() * cv::Vec3d(1.0, 0.0, 1.0), far = cam.groundToImage() * cv::Vec3d(4.0, 0.0, 1.0);
  const cv::Vec3d left = cam.groundToImage() * cv::Vec3d(2.0, 1.0, 1.0);
  EXPECT_LT(far[1] / far[2], near[1] / near[2]);
  EXPECT_LT(left[0] / left[2], cam.config().width / 2.0);
  EXPECT_EQ(cam.render(sim::CameraFrame{}).cols, cam.config().width);
}
