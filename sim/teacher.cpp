#include "sim/teacher.h"

#include <algorithm>
#include <cmath>

#include "core/operators.h"

namespace scaffold::sim {

View viewOf(const std::vector<core::TraceStep>& trace, core::Outcome outcome, const Course& course) {
  View v{{}, outcome, course};
  v.steps.reserve(trace.size());
  for (const auto& s : trace) v.steps.push_back({s.x, s.y, s.theta, s.a[0], s.a[1], s.support_level});
  return v;
}

Teacher::Teacher(const Track& track, TeacherConfig cfg) : track_(track), cfg_(cfg) {}

double Teacher::goodSpeed(double s) const {
  double kmax = 0;
  const auto& sm = track_.samples();
  // Samples are ordered by s; scan the preview window.
  auto it = std::lower_bound(sm.begin(), sm.end(), s, [](const TrackSample& a, double x) { return a.s < x; });
  for (; it != sm.end() && it->s <= s + cfg_.preview; ++it) kmax = std::max(kmax, std::abs(it->curvature));
  double v = cfg_.top_speed;
  if (kmax > 1e-9) v = std::min(v, std::sqrt(cfg_.lateral_accel / kmax));
  return v;
}

double Teacher::courseGoodSpeed(const Course& c) const {
  double sum = 0;
  int n = 0;
  for (double s = c.s_start; s <= c.s_end; s += 0.1) sum += goodSpeed(s), ++n;
  return n ? sum / n : cfg_.top_speed;
}

namespace {
using core::FeedbackItem;
FeedbackItem op(int first, int last, int id, const std::string& param) {
  return {first, last, false, id, core::parameterIndex(id, param)};
}
}  // namespace

std::vector<core::FeedbackItem> Teacher::critique(const View& v) const {
  std::vector<FeedbackItem> items;
  const int n = static_cast<int>(v.steps.size());
  if (n == 0) return items;
  // Read the path against the track: arc length, lateral offset, curvature ahead.
  std::vector<double> s(static_cast<std::size_t>(n)), lat(static_cast<std::size_t>(n)), curv(static_cast<std::size_t>(n)),
      heading(static_cast<std::size_t>(n));
  Track::Projection pr = track_.project(v.steps[0].x, v.steps[0].y);
  for (int i = 0; i < n; ++i) {
    const auto& st = v.steps[static_cast<std::size_t>(i)];
    pr = track_.project(st.x, st.y, i ? &pr : nullptr);
    s[static_cast<std::size_t>(i)] = pr.s;
    lat[static_cast<std::size_t>(i)] = pr.lateral;
    curv[static_cast<std::size_t>(i)] = track_.samples()[pr.index].curvature;
    heading[static_cast<std::size_t>(i)] = track_.samples()[pr.index].heading;
  }
  auto meanCurv = [&](int a, int b) {
    double k = 0;
    for (int i = a; i <= b; ++i) k += curv[static_cast<std::size_t>(i)];
    return k / (b - a + 1);
  };
  const double straight = cfg_.turn_curvature;
  // Does the robot's path turn the track's way (curvature k) over [a, b]? Its curvature,
  // commanded omega over v, at least turn_curvature the track's way: a person sees a path that
  // bends with the turn. One that runs straight (or bends the other way) into a border is not
  // helped by operator 7, which scales omega (0.75 x 0 is 0) and changes only v; a person
  // rotates it toward the centre (operator 0) instead.
  auto turnsWithTrack = [&](int a, int b, double k) {
    double w = 0, vs = 0;
    for (int i = a; i <= b; ++i) w += v.steps[static_cast<std::size_t>(i)].omega, vs += v.steps[static_cast<std::size_t>(i)].v;
    return vs > 1e-9 && (k > 0 ? w / vs : -w / vs) >= straight;
  };
  int good_until = n - 1;  // steps after this were part of the failure
  // 1. How the run ended.
  if (v.outcome == core::Outcome::OffTrack) {
    const int last = n - 1, first = std::max(0, last - cfg_.failure_lookback);
    const double exit_side = lat[static_cast<std::size_t>(last)] > 0 ? 1.0 : -1.0;  // + left
    const double k = meanCurv(first, last);
    if (std::abs(k) < straight || !turnsWithTrack(first, last, k)) {
      // Drifted off a straight, or ran off a turn without turning with it: rotate back toward
      // the centre.
      items.push_back(op(first, last, 0, exit_side > 0 ? "cw" : "ccw"));
    } else {
      // Turned with the turn: too little (out on the outside) or too much (the inside).
      const bool outside = (k > 0) != (exit_side > 0);
      items.push_back(op(first, last, 7, outside ? "tighten" : "loosen"));
    }
    // The stretch just before it belongs to the same mistake: one coherent correction, not
    // a second, possibly contrary one next to it.
    good_until = first - 1 - cfg_.window;
  } else if (v.outcome == core::Outcome::Stopped || v.outcome == core::Outcome::Timeout) {
    const int last = n - 1, first = std::max(0, last - cfg_.window);
    items.push_back(op(first, last, 1, "inc"));
    good_until = first - 1;
  }
  // 2. The rest, in windows of 1 s: the worst problem found becomes the next item.
  struct Cand {
    double score;
    FeedbackItem item;
  };
  std::vector<Cand> cands;
  const double free_half = track_.freeHalfWidth();
  for (int a = 0; a + cfg_.window / 2 <= good_until; a += cfg_.window) {
    const int b = std::min(good_until, a + cfg_.window - 1);
    double vmean = 0, vgood = 0, maxlat = 0;
    int weak = 0;
    for (int i = a; i <= b; ++i) {
      const auto u = static_cast<std::size_t>(i);
      vmean += v.steps[u].v;
      vgood += goodSpeed(s[u]);
      maxlat = std::max(maxlat, std::abs(lat[u]));
      weak += v.steps[u].support_level >= cfg_.weak_level;
    }
    const int len = b - a + 1;
    vmean /= len, vgood /= len;
    const double lat_end = lat[static_cast<std::size_t>(b)], lat_start = lat[static_cast<std::size_t>(a)];
    // Where the robot is heading at the window's end, as a person sees it from the heading
    // tick: the lateral offset heading_lookahead seconds on at the commanded speed.
    const ViewStep& end = v.steps[static_cast<std::size_t>(b)];
    const double lat_ahead =
        lat_end + end.v * std::sin(end.theta - heading[static_cast<std::size_t>(b)]) * cfg_.heading_lookahead;
    const double border = cfg_.border_fraction * free_half;
    const bool heading_out = std::abs(lat_ahead) > border && std::abs(lat_ahead) > std::abs(lat_end);
    if ((maxlat > border && std::abs(lat_end) > std::abs(lat_start)) || heading_out) {
      // Close to a border and moving toward it, or heading for one: steer back toward the
      // centre, on the side it is heading for.
      const double side = heading_out ? lat_ahead : lat_end;
      const double k = meanCurv(a, b);
      const bool outside = (k > 0) != (side > 0);
      FeedbackItem it = std::abs(k) < straight || !turnsWithTrack(a, b, k) ? op(a, b, 0, side > 0 ? "cw" : "ccw")
                        : outside                                      ? op(a, b, 7, "tighten")
                                                                       : op(a, b, 7, "loosen");
      cands.push_back({2.0 + std::max(maxlat, heading_out ? std::abs(lat_ahead) : 0.0) / free_half, it});
    } else if (vmean > cfg_.fast_fraction * vgood) {
      // Faster than the teacher would drive here, in any run: a person who asks for speed
      // where the robot dawdles also asks it to slow down where it races (before a turn
      // most of all); in turns at the same radius.
      const bool turn = std::abs(meanCurv(a, b)) >= straight;
      cands.push_back({1.0 + (vmean / vgood - 1.0), turn ? op(a, b, 6, "dec") : op(a, b, 3, "dec")});
    } else if (v.outcome == core::Outcome::Success && vmean < cfg_.slow_fraction * vgood) {
      // Too slow for this stretch: faster; in turns keep the radius (adjust both). Only once
      // the run reaches the finish: first get it round, then make it fast.
      const bool turn = std::abs(meanCurv(a, b)) >= straight;
      cands.push_back({1.0 + (1.0 - vmean / vgood), turn ? op(a, b, 6, "inc") : op(a, b, 3, "inc")});
    } else if (weak > len / 2 && vmean >= cfg_.standing_speed) {
      // Well driven where the colours show thin data: credit. Not standing still at the start.
      cands.push_back({0.5 + static_cast<double>(weak) / len, FeedbackItem{a, b, true, -1, -1}});
    }
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) { return x.score > y.score; });
  for (const auto& c : cands) {
    if (static_cast<int>(items.size()) >= cfg_.max_items) break;
    items.push_back(c.item);
  }
  return items;
}

PracticeJudge::PracticeJudge(const Teacher& t, const Course& c, int budget)
    : teacher_(t), good_speed_(t.courseGoodSpeed(c)), budget_(budget) {}

bool PracticeJudge::record(const View& v, double completion, double speed_mean) {
  ++runs_;
  const auto& cfg = teacher_.config();
  const bool good = v.outcome == core::Outcome::Success && speed_mean >= cfg.good_fraction * good_speed_;
  streak_ = good ? streak_ + 1 : 0;
  // Rank a run as a person would: how far it got, then how fast; follow the trend of the
  // mean rank over the last trend_window runs.
  scores_.push_back(completion + 10.0 * std::min(1.0, speed_mean / good_speed_));
  // A trend is judged only once a full window of runs exists: the mean of the first one or
  // two runs is one lucky or unlucky run, not a trend, and must not set the bar that later
  // windows have to beat. Patience counts from the first full window.
  const auto w = static_cast<std::size_t>(std::max(1, cfg.trend_window));
  if (scores_.size() >= w) {
    double trend = 0;
    for (std::size_t i = scores_.size() - w; i < scores_.size(); ++i) trend += scores_[i];
    trend /= static_cast<double>(w);
    if (scores_.size() == w || trend > best_ + cfg.trend_margin) best_ = trend, since_best_ = 0;
    else ++since_best_;
  }
  if (streak_ >= cfg.satisfied_runs) reason_ = "satisfied";
  else if (since_best_ >= cfg.patience) reason_ = "no further improvement";
  else if (runs_ >= budget_) reason_ = "budget";
  stopped_ = !reason_.empty();
  return stopped_;
}

}  // namespace scaffold::sim
