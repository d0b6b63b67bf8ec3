#include "sim/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

namespace scaffold::sim {

namespace {
constexpr uint16 kBorderCategory = 0x0002;

// The first border crossing along a step's motion.
struct CrossingCallback : b2RayCastCallback {
  bool hit = false;
  float fraction = 1.0f;  // of the motion, at the nearest crossing
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float frac) override {
    if (f->GetFilterData().categoryBits != kBorderCategory) return -1.0f;  // ignore the robot
    hit = true;
    fraction = std::min(fraction, frac);
    return frac;  // clip the ray here: later reports can only be nearer
  }
};

void addChain(b2Body* body, const std::vector<Vec2>& pts, std::size_t stride) {
  std::vector<b2Vec2> v;
  for (std::size_t i = 0; i < pts.size(); i += stride) v.emplace_back(static_cast<float>(pts[i].x), static_cast<float>(pts[i].y));
  if ((pts.size() - 1) % stride != 0) v.emplace_back(static_cast<float>(pts.back().x), static_cast<float>(pts.back().y));
  b2ChainShape chain;
  chain.CreateChain(v.data(), static_cast<int32>(v.size()), v.front(), v.back());
  b2FixtureDef fd;
  fd.shape = &chain;
  fd.filter.categoryBits = kBorderCategory;
  body->CreateFixture(&fd);
}

void addEdge(b2Body* body, const Vec2& a, const Vec2& b) {
  b2EdgeShape e;
  e.SetTwoSided(b2Vec2(static_cast<float>(a.x), static_cast<float>(a.y)), b2Vec2(static_cast<float>(b.x), static_cast<float>(b.y)));
  b2FixtureDef fd;
  fd.shape = &e;
  fd.filter.categoryBits = kBorderCategory;
  body->CreateFixture(&fd);
}
}  // namespace

World::World(const Track& track, WorldConfig cfg) : track_(track), cfg_(cfg) {
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  b2BodyDef bd;
  b2Body* ground = world_->CreateBody(&bd);
  // Chain vertices every ~0.1 m: chord error on a 2 m arc is below 1 mm.
  const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.1 / 0.05)));
  addChain(ground, track.leftCollision(), stride);
  addChain(ground, track.rightCollision(), stride);
  // End caps close the run-in and run-out.
  addEdge(ground, track.leftCollision().front(), track.rightCollision().front());
  addEdge(ground, track.leftCollision().back(), track.rightCollision().back());

  b2BodyDef rd;
  rd.type = b2_dynamicBody;
  rd.allowSleep = false;
  rd.bullet = false;
  robot_ = world_->CreateBody(&rd);
  b2CircleShape c;
  c.m_radius = 0.05f;  // the robot is a point; a small sensor keeps the body a real Box2D body
  b2FixtureDef fd;
  fd.shape = &c;
  fd.isSensor = true;
  fd.density = 1.0f;
  fd.filter.categoryBits = 0x0001;
  fd.filter.maskBits = 0x0000;  // no contacts with the borders: crossing is found by ray cast
  robot_->CreateFixture(&fd);
}

World::~World() = default;

void World::reset(const Pose& p, const core::Act& measured) {
  robot_->SetTransform(b2Vec2(static_cast<float>(p.x), static_cast<float>(p.y)), static_cast<float>(p.theta));
  robot_->SetLinearVelocity(b2Vec2(0, 0));
  robot_->SetAngularVelocity(0);
  measured_ = measured;
  off_track_ = false;
  crossing_ = 1.0;
}

bool World::step(const core::Act& action, Rng& rng) {
  const core::Act a = cfg_.limits.clamp(action);
  const double v = a[0] + rng.normal(cfg_.noise_v_sd);
  const double w = a[1] + rng.normal(cfg_.noise_omega_sd);
  measured_ = core::Act(v, w);
  const b2Vec2 before = robot_->GetPosition();
  const float th = robot_->GetAngle();
  robot_->SetLinearVelocity(b2Vec2(static_cast<float>(v * std::cos(th)), static_cast<float>(v * std::sin(th))));
  robot_->SetAngularVelocity(static_cast<float>(w));
  world_->Step(static_cast<float>(cfg_.dt), 1, 1);
  const b2Vec2 after = robot_->GetPosition();
  if ((after - before).LengthSquared() > 1e-12f) {
    CrossingCallback cb;
    world_->RayCast(&cb, before, after);
    if (cb.hit) off_track_ = true, crossing_ = cb.fraction;
  }
  return !off_track_;
}

Pose World::pose() const {
  const b2Vec2 p = robot_->GetPosition();
  return {p.x, p.y, robot_->GetAngle()};
}

}  // namespace scaffold::sim
