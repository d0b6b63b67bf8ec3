// The teaching methods compared on one domain, one learner and one scripted teacher
// (docs/methods.md), and what each costs the teacher.
//  - fps:      advice-operators and credit on segments of practice runs (the paper's method);
//  - demo:     the same segments demonstrated again from where the robot was (the paper's
//              "more demonstration" baseline);
//  - dagger:   the teacher labels the observations a practice run visited with the action it
//              wants there (Ross et al. 2011);
//  - hgdagger: the teacher takes over a practice run when it judges the robot heading for
//              trouble, drives until it is safe again, and hands back; the steps it drove are
//              data (Kelly et al. 2019);
//  - coach:    the teacher watches a practice run and presses "more" or "less" of v or omega
//              where the robot is clearly off what it wants; each key moves that step's action
//              by a fixed amount (COACH, Celemin & Ruiz-del-Solar 2015; sim/coach.h).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace scaffold::sim {

enum class Method { Fps, Demo, Dagger, HgDagger, Coach };
std::string methodName(Method m);                  // "fps", "demo", "dagger", "hgdagger", "coach"
bool parseMethod(const std::string& s, Method& m);  // false for anything else
// A comma-separated list ("fps,demo,dagger,hgdagger,coach"), each at most once, returned in that
// order; std::invalid_argument naming the bad entry.
std::vector<Method> parseMethods(const std::string& list);
// The letter the method's policies carry: PF_F / SF_F for fps, PD_F / SD_F for demo (the
// paper's names), PA_F / SA_F for dagger, PH_F / SH_F for hgdagger, PC_F / SC_F for coach.
char methodLetter(Method m);

// The teacher's time per gesture, in seconds: the constants of the estimate in
// TeacherEffort::seconds (docs/methods.md gives the reasons).
struct EffortModel {
  double per_segment = 10;       // selecting a segment of a run and choosing what to do with it
  double per_demonstration = 5;  // starting a demonstration and keeping it
  double per_takeover = 3;       // noticing trouble and taking control
  double per_label = 0.1;        // one action label (labels at 10 Hz: a run's duration again)
  bool operator==(const EffortModel&) const = default;
};

// What teaching cost the teacher, summed over runs.
struct TeacherEffort {
  int key_presses = 0;          // keys: teleoperation (demonstrations, take-overs) and coach's corrections
  int feedback_items = 0;       // advice-operators and credit given (fps)
  int stretches = 0;            // segments demonstrated again (demo)
  int demonstrations = 0;       // demonstrations driven (kept or discarded)
  int takeovers = 0;            // practice runs' take-overs (hgdagger)
  int labels = 0;               // action labels given (dagger)
  int taken_back = 0;           // answers the teacher took back (fps, demo; sim/correction_check.h)
  int practice_runs = 0;
  double driven_seconds = 0;    // the teacher drove: demonstrations and take-overs
  double watched_seconds = 0;   // practice runs watched while the robot drove
  std::size_t datapoints = 0;   // points the answers added to the datasets
  TeacherEffort& operator+=(const TeacherEffort& o);
  // The estimate of the teacher's time: watched and driven seconds plus a fixed cost per
  // gesture (the model's constants).
  double seconds(const EffortModel& m = {}) const;
};

}  // namespace scaffold::sim
