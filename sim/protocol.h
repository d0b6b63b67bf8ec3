// The paper's whole protocol (SPEC section 4), run headlessly with the scripted teacher:
// PD_I (3 demonstrations per primitive), PF_F (feedback on the regions), PD_F (more
// demonstrations instead), SF_I / SF_F (feedback on the full track), SD_I / SD_F (more
// demonstrations on the full track), SF_STAR / SD_STAR (both arms after the same number of
// practice runs, the smaller of the two), the learning curve, the evaluation of every policy
// and of SF_F on other tracks. FPS and the baseline get the same teacher, rules, budgets and
// seeds; the baseline's answer to a practice run is a demonstration of each stretch the
// teacher would have corrected (docs/teacher.md). Beside them, on request, the interactive-
// imitation methods DAgger, HG-DAgger and COACH with the same phases, budgets, stop rules and seeds
// (sim/methods.h, docs/methods.md); every method's teacher effort is counted.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/session.h"
#include "sim/coach.h"
#include "sim/demonstrator.h"
#include "sim/evaluation.h"
#include "sim/intervention.h"
#include "sim/methods.h"
#include "sim/teacher.h"

namespace scaffold::sim {

struct ProtocolConfig {
  std::uint64_t seed = 1;
  bool quick = false;
  int jobs = 1;
  int demos = 3;              // per primitive (PD_I)
  int phase1_budget = 40;     // practice runs per primitive
  int phase2_budget = 160;    // full-track practice runs
  int eval_runs = 50;
  int curve_every = 10;       // full-track practice runs between learning-curve samples
  int curve_runs = 10;        // executions per learning-curve sample
  // The methods taught (fps and demo always: the paper's comparison), in methodName order.
  std::vector<Method> methods = {Method::Fps, Method::Demo};
  int label_every = 3;        // dagger: steps between labels (10 Hz)
  CoachConfig coach;          // coach: the watching teacher's keys
  // Runs whose full trace (observations and actions) the sessions keep; older runs keep their
  // path (core::History::keep_full_traces). `reproduce --keep-traces all` keeps every run's.
  int keep_full_traces = 5;
  TeacherConfig teacher;
  DemonstratorConfig demonstrator;
  InterventionConfig intervention;  // hgdagger's gate
  EffortModel effort;
  EpisodeConfig episode;
  core::LearnerConfig learner;
  // Tracks the final SF_F is also evaluated on, with no further teaching (generalisation).
  std::vector<Track> generalisation;
  // The --quick settings: fewer practice runs and 10 evaluation executions.
  static ProtocolConfig quickConfig(std::uint64_t seed);
};

struct Development {
  int practice_runs = 0;
  std::size_t datapoints = 0;  // new points added by feedback or demonstration
  std::string stop_reason;
  TeacherEffort effort;        // what this development cost the teacher
};

struct CurvePoint {
  int practice_runs = 0;  // full-track practice runs so far
  Summary summary;
  TeacherEffort effort;   // the method's whole effort so far (demonstrations, phase 1, phase 2)
};

// One method's course through the protocol: its final scaffolded policy (e.g. "SF_F"), the
// effort of all of it, and its learning curve over full-track practice.
struct MethodResult {
  Method method = Method::Fps;
  std::string final_policy;
  TeacherEffort effort;
  std::vector<CurvePoint> curve;
};

struct PolicyEvaluation {
  std::string name;     // e.g. "PF_F.left", "SF_F", "SF_F@tight" (on another track)
  std::string course;   // region name or "full"
  std::string track;    // the track's name
  double max_curvature = 0;  // 1/m: that track's sharpest turn (Track::maxCurvature)
  Summary summary;
  std::vector<RunResult> runs;
};

// The paper's primitives, in order: the protocol's datasets and regions, the report's rows.
inline const std::vector<std::string> kPrimitives = {"left", "straight", "right"};

struct ProtocolResult {
  std::vector<PolicyEvaluation> evaluations;  // in report order
  const PolicyEvaluation* evaluation(const std::string& name) const;  // null if absent
  // "PD_I" (the shared demonstrations), "PF_F.left", "PD_F.left", ..., "SF_F", "SF_STAR",
  // "SD_F", "SD_STAR", and the other methods' ("PA_F.left", "SA_F", ...)
  std::map<std::string, Development> development;
  std::vector<CurvePoint> learning_curve;  // fps's (the paper's Fig. 6)
  std::vector<MethodResult> methods;       // in ProtocolConfig::methods order
  core::Session session;       // FPS: the final SF_F session, with the history of every run
  core::Session demo_session;  // the more-demonstration baseline's final session
  // The other methods' final sessions (dagger, hgdagger, coach), when they were taught.
  std::vector<std::pair<Method, core::Session>> method_sessions;
  std::vector<std::vector<core::TraceStep>> selection_runs;  // five SF_F full-track runs (Fig. 3)
};

using Progress = std::function<void(const std::string&)>;

ProtocolResult runProtocol(const Track& track, const ProtocolConfig& cfg, const Progress& progress = {});

// Soak: PD_I and phase 1 with feedback as in the protocol, then `runs` full-track practice
// runs with the scripted teacher's feedback, never stopping early. After each run,
// `after_run(run, seconds of that run incl. feedback and re-derivation, total datapoints,
// total trace steps kept in the history)`.
using SoakCallback = std::function<void(int, double, std::size_t, std::size_t)>;
core::Session runSoak(const Track& track, const ProtocolConfig& cfg, int runs, const SoakCallback& after_run,
                      const Progress& progress = {});

}  // namespace scaffold::sim
