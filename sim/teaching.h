// The teaching operations, in one place for the scripted protocol (sim/protocol) and the
// workstation (ui/): demonstrate, practise, give feedback, delete a demonstration, preview a
// correction, record runs, derive seeds; all runs on one arena with one episode
// configuration. No Qt. The data flow of every operation is the same:
//   the arena drives an episode (sim) -> the learner predicts its actions (core) -> the run
//   is recorded -> the teacher (a person or the scripted teacher) answers with a
//   demonstration or feedback -> the learner routes the new points (core) -> update()
//   re-derives the stale policies, explicitly, once per answered run.
#pragma once
#include <functional>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/history.h"
#include "core/learner.h"
#include "core/session.h"
#include "sim/episode.h"
#include "sim/teacher.h"

namespace scaffold::sim {

// Where every run of a teaching session happens: the track, its camera and the one episode
// configuration that demonstrations, practice runs, evaluations and replays all use.
class Arena {
 public:
  explicit Arena(Track track, EpisodeConfig cfg = {}, std::string track_file = {});
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  const Track& track() const { return track_; }
  const Camera& camera() const { return camera_; }
  const EpisodeConfig& episode() const { return cfg_; }
  const std::string& trackFile() const { return track_file_; }  // where the track was read (informational)
  // Throws std::invalid_argument for a region the track does not have.
  Course course(const core::CourseId& c) const { return courseFor(track_, c); }
  // A live episode (teleoperation), stepped by its caller.
  std::unique_ptr<Episode> begin(const core::CourseId& c, std::uint64_t seed) const;
  EpisodeResult run(const core::CourseId& c, Controller& controller, std::uint64_t seed) const;
  // On an explicit course (e.g. one stretch of the track), optionally from a given start.
  std::unique_ptr<Episode> begin(const Course& c, std::uint64_t seed, const std::optional<StartState>& start) const;
  EpisodeResult run(const Course& c, Controller& controller, std::uint64_t seed,
                    const std::optional<StartState>& start) const;

 private:
  Track track_;
  EpisodeConfig cfg_;
  Camera camera_;
  std::string track_file_;
};

// Seeds of the runs. The protocol's streams are the same for FPS and the baseline.
namespace seeds {
std::uint64_t demo(std::uint64_t seed, int primitive, int k);      // k-th demonstration of a primitive
std::uint64_t practice(std::uint64_t seed, int primitive, int i);  // i-th phase-1 practice run on it
std::uint64_t fullPractice(std::uint64_t seed, int i);             // i-th full-track practice run
std::uint64_t fullDemo(std::uint64_t seed, int i);                 // the baseline's answer to it
// The k-th stretch demonstration answering phase-`phase` practice run i (primitive j, or -1
// for the full track).
std::uint64_t stretchDemo(std::uint64_t seed, int phase, int j, int i, int k);
// The teacher's hands when it takes over phase-`phase` practice run i (hgdagger).
std::uint64_t takeover(std::uint64_t seed, int phase, int j, int i);
std::uint64_t curve(std::uint64_t seed);                           // learning-curve evaluations
std::uint64_t evaluation(std::uint64_t seed);                      // final evaluations, every policy
// The workstation: the n-th run started in the window (n = 1, 2, ...) of a session whose
// next run id is next_id.
std::uint64_t workstation(core::RunKind kind, std::uint64_t n, int next_id);
}  // namespace seeds

// What undo restores: the learner with its derived policies, and the history.
struct TeachingState {
  core::Learner learner;
  core::History history;
};

// A correction before it is applied, as the teacher sees it.
struct CorrectionPreview {
  std::vector<core::Act> executed, corrected;  // the segment's actions before and after
  core::Act executed_mean = core::Act::Zero(), corrected_mean = core::Act::Zero();
  // The path the corrected actions drive, noise-free (Eq. 3) from the pose at the segment's
  // first step: that pose, then one point per step. World frame, metres.
  std::vector<Vec2> ghost;
  std::vector<int> policies;  // segmentPolicies of the segment
};

// One stretch [first, last] of a run, to be demonstrated again: the course from the arc length
// of the robot at step `first` to that at step `last` (at least 0.5 m), the robot's pose and
// measured velocity at `first`, and the velocity it was commanded there (where the teleop
// target starts, so that the robot does not stop when the teacher takes over).
struct Stretch {
  core::CourseId course = core::CourseId::full();  // the run's course: where the points go
  Course along;           // the stretch itself
  StartState start;
  core::Act target = core::Act::Zero();
  int run = -1, first = -1, last = -1;  // the run and steps it was taken from (the run and first are recorded)
};

// The datasets that predicted steps first..last of a run, first seen first (-1: teleoperation).
std::vector<int> segmentPolicies(const core::RunRecord& run, int first, int last);

// The noise-free motion model (paper Eq. 3) driven from `start` with one action per step of
// dt seconds: start, then the position after each step.
std::vector<Vec2> drivenPath(const Pose& start, const std::vector<core::Act>& actions, double dt);

class Teaching {
 public:
  // On an arena that outlives the teaching (the protocol).
  Teaching(const Arena& arena, TeachingState state);
  // The workstation's: a new session on a track file, or one read from a session file; both
  // own their arena (default episode configuration). Throw std::runtime_error with the file
  // and the problem.
  static std::unique_ptr<Teaching> onTrack(const std::string& track_path);
  // A new session on a track already read (`track_file`: where it came from, informational).
  static std::unique_ptr<Teaching> onTrack(Track track, std::string track_file);
  static std::unique_ptr<Teaching> open(const std::string& session_path);
  // A session already read or made (`source`: where it came from, for messages).
  static std::unique_ptr<Teaching> fromSession(const core::Session& s, const std::string& source);
  Teaching(const Teaching&) = delete;
  Teaching& operator=(const Teaching&) = delete;

  const Arena& arena() const { return *arena_; }
  const core::Learner& learner() const { return s_.learner; }
  const core::History& history() const { return s_.history; }
  const TeachingState& state() const { return s_; }
  void restore(TeachingState s) { s_ = std::move(s); }
  // The same, but ids never go back: next_id stays at the highest yet, so one id names one run
  // for as long as the session is taught (the window's undo and redo; a study log joins on
  // the ids). restore() keeps the protocol's sessions as they were, byte for byte.
  void restoreKeepingIds(TeachingState s) {
    const int next = s_.history.next_id;
    s_ = std::move(s);
    s_.history.next_id = std::max(next, s_.history.next_id);
  }
  void setPhase(int phase) { s_.history.phase = phase; }
  // The session file image, made now from the learner, the history and the evaluations.
  core::Session image() const;
  // The wall clock that stamps runs (recorded_at) and feedback (given_at), as UTC text
  // (core::utcTimeProblem's form). Unset, nothing is stamped: the protocol's sessions are the
  // same bytes for a seed. The window sets it, so a study can tell when each thing was done.
  void setClock(std::function<std::string()> clock) { clock_ = std::move(clock); }
  // Evaluations taken in this session (the window's Evaluate table), saved with it. They are
  // measurements, not teaching: undoing teaching leaves them.
  const std::vector<core::EvaluationRecord>& evaluations() const { return evaluations_; }
  void addEvaluation(core::EvaluationRecord e) { evaluations_.push_back(std::move(e)); }
  void clearEvaluations() { evaluations_.clear(); }

  // The course's own policy: its region's primitive (std::invalid_argument when the learner
  // has no primitive of that name), the scaffolded policy on the full track.
  core::PolicyId policyFor(const core::CourseId& c) const;

  // A finished demonstration on course c (started from `seed`) is kept: its steps are added
  // to the course's primitive dataset or, on the full track, each routed by the FPS rule
  // (Learner::addDemonstration); the run is recorded. `added`: points per dataset. `stretch`:
  // the stretch it demonstrated, if it took over one (the record names its run and step).
  const core::RunRecord& keepDemonstration(const core::CourseId& c, std::uint64_t seed, const EpisodeResult& episode,
                                           core::RouteCounts* added = nullptr, const Stretch* stretch = nullptr);
  // A whole demonstration by scripted hands (a Demonstrator), kept.
  const core::RunRecord& demonstrate(const core::CourseId& c, std::uint64_t seed, Controller& hands,
                                     core::RouteCounts* added = nullptr);
  // The stretch [first, last] of `run` (which needs its full trace); std::invalid_argument for
  // a segment outside it.
  Stretch stretchOf(const core::RunRecord& run, int first, int last) const;
  // A demonstration of that stretch from its start (Demonstrator hands: its teleop target is
  // set to the stretch's), kept like any demonstration unless it left the track: a careful
  // teacher discards a demonstration that failed. Returns the kept run, or null. `driven`:
  // the seconds it lasted, kept or not.
  const core::RunRecord* demonstrateStretch(const Stretch& s, std::uint64_t seed, Controller& hands,
                                            core::RouteCounts* added = nullptr, double* driven = nullptr);

  // A practice run of `policy` (by default the course's own) from `seed`, recorded. Phase 1
  // for a dataset policy; the scaffolded policy's runs are phase 2 and move the session to
  // phase 2. Throws std::runtime_error when the policy has no data yet.
  const core::RunRecord& practise(const core::CourseId& c, std::uint64_t seed);
  const core::RunRecord& practise(core::PolicyId policy, const core::CourseId& c, std::uint64_t seed);
  // A practice run of `policy` driven elsewhere (live in the window, or supervised by the
  // scripted teacher), recorded; the steps a teacher drove after taking over
  // (ActionMode::Intervention) are added as data, placed as a demonstration's steps are (into
  // the primitive's dataset, or routed by the FPS rule for the scaffolded policy), origin
  // Intervention with the run's id. `added`: points per dataset. The policy must be up to
  // date (it drove the run); std::runtime_error when it has no data.
  const core::RunRecord& recordPractice(core::PolicyId policy, const core::CourseId& c, std::uint64_t seed,
                                        const EpisodeResult& r, core::RouteCounts* added = nullptr);

  // What the F3MRP view shows of a run: what the scripted teacher judges.
  View view(const core::RunRecord& run) const;
  // One feedback item on the latest practice run (the one with a full trace): its points are
  // routed into the learner (phase of the run) and the item recorded with the run. Throws
  // std::runtime_error without such a run, std::invalid_argument for a bad item.
  // `suggested`: the item is the scripted teacher's suggestion, applied as suggested (recorded
  // with it for studies of teaching).
  core::RouteCounts giveFeedback(const core::FeedbackItem& item, bool suggested = false);
  // Action labels (step index, action) on the latest practice run (DAgger): placed as a
  // demonstration's steps are, origin Label with the run's id. Throws as giveFeedback does.
  core::RouteCounts giveLabels(const std::vector<std::pair<int, core::Act>>& labels);
  // The corrected actions and ghost path of an item on `run` (which needs its full trace).
  CorrectionPreview preview(const core::RunRecord& run, const core::FeedbackItem& item) const;
  // Deletes demonstration `id`: its points from every dataset and its run from the history.
  // Returns the points removed; std::invalid_argument when `id` is not a demonstration.
  std::size_t deleteDemonstration(int id);

  // Takes back the answer to practice run `run`: the learner as it was before the answer
  // (`before`, up to date), the run's feedback items removed, and the demonstrations the answer
  // added (runs with ids in [first_added, end_added)) removed from the history. Runs recorded
  // since stay. std::invalid_argument when `run` is not in the history.
  void takeBack(core::Learner before, int run, int first_added, int end_added);
  // The window's: takes back the feedback given on run `run` in a session whose learner before
  // it is not kept (an opened one): its points removed from every dataset, its items from the
  // record; the policies then need re-deriving, which re-tunes as the learner's rules say.
  // Returns the points removed; std::invalid_argument when the run has no feedback.
  std::size_t takeBackFeedback(int run);

  // Re-derives what the changes made stale (Learner::update); all of it, or what `policy` needs.
  void update(const core::TaskControl& control = {}) { s_.learner.update(control); }
  void update(core::PolicyId policy, const core::TaskControl& control = {}) { s_.learner.update(policy, control); }

  // The seed of the workstation's next run of this kind.
  std::uint64_t nextSeed(core::RunKind kind) { return seeds::workstation(kind, ++draws_, s_.history.next_id); }

 private:
  core::RunRecord& record(int id, core::RunKind kind, core::PolicyId policy, const core::CourseId& c,
                          std::uint64_t seed, const EpisodeResult& r);
  std::unique_ptr<Arena> own_arena_;
  const Arena* arena_;
  TeachingState s_;
  std::uint64_t draws_ = 0;  // runs started in the window, not undone with the state
  std::vector<core::EvaluationRecord> evaluations_;
  std::function<std::string()> clock_;
  std::string now() const { return clock_ ? clock_() : std::string(); }
};

}  // namespace scaffold::sim
