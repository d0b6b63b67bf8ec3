// The scripted teacher's eyes: feedback chosen from what the F3MRP view shows a person
// (docs/teacher.md). It sees the driven path drawn over the track (positions, headings),
// the speeds, the support colours and where and how the run ended; it never sees datasets,
// bandwidths or predictions. It returns feedback items, each a segment of timesteps with
// credit or an advice-operator, and decides when practice on a course should stop.
#pragma once
#include <string>
#include <vector>

#include "core/trace.h"
#include "sim/episode.h"
#include "sim/track.h"

namespace scaffold::sim {

// What the F3MRP view shows for one step.
struct ViewStep {
  double x, y, theta;  // the path point and heading tick
  double v, omega;     // commanded speeds (the speed plot)
  int support_level;   // the support colour (0: within kappa 1 ... kappas.size(): weak)
};
struct View {
  std::vector<ViewStep> steps;
  core::Outcome outcome;
  Course course;
};
View viewOf(const std::vector<core::TraceStep>& trace, core::Outcome outcome, const Course& course);

struct TeacherConfig {
  // The teacher's idea of a good speed at each place: fast on straights, limited by a
  // lateral acceleration it accepts in turns, judged on the track `preview` m ahead.
  double top_speed = 3.0;        // m/s
  double lateral_accel = 2.0;    // m/s^2
  double preview = 1.5;          // m
  double slow_fraction = 0.85;   // a stretch below this fraction of the good speed is "too slow"
  double fast_fraction = 1.15;   // ... above this fraction "too fast" (the same margin above)
  double border_fraction = 0.6;  // |lateral offset| above this fraction of the free half width is "too close"
  double heading_lookahead = 0.5;  // s: the border rule also reads the offset this far ahead along the heading
  // 1/m: a stretch of track whose mean curvature is below this is a straight; a path whose
  // curvature (commanded omega / v) is at least this the track's way turns with the turn.
  double turn_curvature = 0.05;
  int window = 30;               // steps (1 s): the length of a feedback segment
  int failure_lookback = 30;     // steps before an off-track exit that get the correction
  int max_items = 2;             // feedback items per practice run
  int weak_level = 2;            // support colours at or beyond this are "thin data" worth credit
  // m/s: a window whose mean commanded speed is below this is the robot standing (the
  // episode's stop speed), not driving well: it gets no credit, which would teach it to stand.
  double standing_speed = 0.05;
  // Stopping: satisfied after `satisfied_runs` complete runs in a row at >= `good_fraction`
  // of the good speed; or when the mean rank of the last `trend_window` runs has not improved
  // by `trend_margin` for `patience` runs (a person judges the trend, not single runs); or
  // the budget. A streak is of one policy: a run that counts toward it (complete, at the good
  // fraction) is not answered, so the teacher watches the same policy again; that is how a
  // careful person tells a policy that is reliable from one that had a few lucky runs.
  int satisfied_runs = 10;
  double good_fraction = 0.8;
  bool answer_good_runs = false;  // true: a run that counts toward the streak is answered too
  int trend_window = 10;
  double trend_margin = 1.0;
  int patience = 30;
  // Taking an answer back (sim/correction_check.h): the run after an answered one fails within
  // [start - before, end + after] m of an answered stretch and more than `margin` of the course
  // short of where each of the `runs` runs before the answered one got.
  bool take_back = true;
  int take_back_runs = 5;
  double take_back_margin = 0.05;  // fraction of the course length
  double take_back_before = 1.0;   // m
  double take_back_after = 3.0;    // m
};

class Teacher {
 public:
  Teacher(const Track& track, TeacherConfig cfg = {});
  std::vector<core::FeedbackItem> critique(const View& v) const;
  // Mean good speed over the course (m/s), and the good speed at arc length s.
  double goodSpeed(double s) const;
  double courseGoodSpeed(const Course& c) const;
  const TeacherConfig& config() const { return cfg_; }

 private:
  const Track& track_;
  TeacherConfig cfg_;
};

// The teacher's record of practice on one course, and its decision to stop.
class PracticeJudge {
 public:
  PracticeJudge(const Teacher& t, const Course& c, int budget);
  // Records a practice run's view; returns true when the teacher stops practising.
  bool record(const View& v, double completion, double speed_mean);
  int runs() const { return runs_; }
  std::string reason() const { return reason_; }
  // Whether the teacher answers the run just recorded with feedback or a demonstration: not
  // when it ended practice, nor when it counted toward the streak (unless answer_good_runs).
  bool answersLastRun() const { return !stopped_ && (streak_ == 0 || teacher_.config().answer_good_runs); }

 private:
  const Teacher& teacher_;
  double good_speed_;
  int budget_, runs_ = 0, streak_ = 0, since_best_ = 0;
  bool stopped_ = false;
  double best_ = -1;
  std::vector<double> scores_;
  std::string reason_;
};

}  // namespace scaffold::sim
