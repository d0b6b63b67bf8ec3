// The workstation's teaching state, apart from any widget: the session, the learner derived
// from it, the track and camera, the current execution, and the operations a teacher uses
// (demonstrate, practise, give feedback), each reversible exactly for undo.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "core/session.h"
#include "sim/episode.h"
#include "sim/teleop.h"

namespace scaffold::ui {

struct Snapshot {  // what undo restores: datasets, history and ids
  std::vector<core::Dataset> datasets;
  std::vector<core::BandwidthState> bandwidths;
  core::BandwidthState selection;
  std::vector<core::RunRecord> history;
  int next_id = 1, phase = 1;
};

class Teaching {
 public:
  // A new session on the track file, or a loaded session (throws std::runtime_error).
  static std::unique_ptr<Teaching> fromTrack(const std::string& track_path);
  static std::unique_ptr<Teaching> fromSession(const std::string& session_path);

  core::Session& session() { return session_; }
  core::Learner& learner() { return *learner_; }
  const sim::Track& track() const { return *track_; }
  const sim::Camera& camera() const { return *camera_; }

  // Course names: "left", "straight", "right" (primitive on its region) or "full" (scaffold).
  sim::Course course(const std::string& name) const;
  // Dataset index of the course's primitive, -1 for the full track.
  int coursePolicy(const std::string& name) const;

  // Teleoperation: a live episode stepped by the GUI timer with the teleop's target.
  void beginDemo(const std::string& course, std::uint64_t seed);
  sim::Episode* demo() { return demo_.get(); }
  sim::Teleop& teleop() { return teleop_; }
  // Adds the finished demonstration to the course's dataset (full track: each point routed
  // by the FPS rule) and records it in the history. Returns points added.
  std::size_t keepDemo();
  void discardDemo() { demo_.reset(); }

  // Runs the course's policy from a seeded start; the result is recorded as a practice run.
  const core::RunRecord& practice(const std::string& course, std::uint64_t seed);
  core::RunRecord* currentRun();  // the latest practice run with a full trace
  // Applies one feedback item to the current run; returns points added per dataset. The
  // affected policies must be re-derived (rederive), which may take a while.
  core::RouteCounts applyFeedback(const core::FeedbackItem& item);
  void rederive(const std::vector<bool>& touched);
  void rederiveAll();

  Snapshot snapshot() const;
  void restore(const Snapshot& s);  // then rederiveAll()

 private:
  core::Session session_;
  std::unique_ptr<core::Learner> learner_;
  std::unique_ptr<sim::Track> track_;
  std::unique_ptr<sim::Camera> camera_;
  std::unique_ptr<sim::Episode> demo_;
  std::string demo_course_;
  std::uint64_t demo_seed_ = 0;
  sim::Teleop teleop_;
  void attachTrack();
};

}  // namespace scaffold::ui
