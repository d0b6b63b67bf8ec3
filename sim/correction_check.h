// Whether an answer helped. A careful person who has answered a practice run (feedback in FPS,
// demonstrated stretches in the baseline) watches the next run, and takes the answer back when
// that run fails where the answer was given and short of where the runs before had got: the
// answer broke what had worked. Judged from what the view shows: how far along the course each
// run got, how it ended, and where the answered stretches were. The rule is the teacher's; the
// protocol carries it out (Teaching::takeBack). Constants: TeacherConfig (docs/teacher.md).
#pragma once
#include <optional>
#include <vector>

#include "core/trace.h"
#include "sim/teacher.h"

namespace scaffold::sim {

// One answered stretch: the arc lengths (m along the course) of its first and last step.
struct AnsweredSpan {
  double from = 0, to = 0;
};

class CorrectionCheck {
 public:
  // `course_length`: m. With `take_back` off in the config, ran() never takes an answer back.
  CorrectionCheck(const TeacherConfig& cfg, double course_length);

  // A practice run ended with `outcome` after `reached` m along the course (its last step).
  // True when the answer to the run before it should be taken back: this run failed (off the
  // track, stopped or out of time; not ended by a person, Aborted), it ended from
  // take_back_before m ahead of an answered stretch's start to take_back_after m past its end,
  // and short of where each of the take_back_runs runs before the answered one got, by more
  // than take_back_margin of the course. Only the run right after an answer is judged so. Call
  // once per run, before answered().
  bool ran(core::Outcome outcome, double reached);
  // The run just given to ran() was answered on these stretches (none: nothing to judge).
  void answered(std::vector<AnsweredSpan> spans);
  // Whether an answer to the run just given to ran() would be judged on the next run (the check
  // is on and enough runs came before it): if not, nothing need be kept to take it back.
  bool judgesNext() const { return line_.has_value(); }

 private:
  struct Pending {
    double line;  // m: a failure before this is short of where the earlier runs got
    std::vector<AnsweredSpan> spans;
  };
  TeacherConfig cfg_;
  double length_;
  std::vector<double> reached_;  // every run's, in order
  std::optional<double> line_;   // for an answer to the latest run: the line its next run is held to
  std::optional<Pending> pending_;
};

}  // namespace scaffold::sim
