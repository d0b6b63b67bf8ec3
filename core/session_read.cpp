// Reading a session file in one streaming pass (core/json_stream.h). The bulk - dataset
// points, traces and feedback - is checked and stored as it arrives, so counts are refused at
// the first value beyond a limit and no DOM of it is ever built. The small members (track,
// settings, scalars of each run) are kept as bounded DOMs and checked with Node once their
// object ends. Checks that need the whole file (dataset names against the primitives, ids,
// references) run when the root object ends.
#include <algorithm>
#include <functional>
#include <set>

#include "core/input_file.h"
#include "core/input_limits.h"
#include "core/json_stream.h"
#include "core/session.h"

namespace scaffold::core {

namespace {

constexpr std::size_t kMaxDatasets = 32;  // twice the primitive limit; exactly 2N is checked at the end
constexpr std::size_t kSmallElements = 10'000, kSmallValues = 200'000;  // a track fits
constexpr const char* kPointHelp = "a point needs 12 values: v,omega,a,b,c,d,target_v,target_omega,kind,op,param,run";

// Memory the decoded session may take: 2 x the file size + 48 MiB. A growing array may hold
// twice its size for a moment, so the process stays within 4 x the file size + ~100 MiB.
// Files Scaffold writes need well under 1 x their size; only hand-made files with unusually
// short numbers (e.g. long runs of "0,") come near the budget.
struct Budget {
  std::size_t limit = 0, used = 0;
  void take(JsonReader& r, std::size_t bytes) {
    used += bytes;
    if (used > limit)
      r.fail("holding this session would take more than " + std::to_string(limit >> 20) +
             " MiB of memory (twice the file's size plus 48 MiB): the file has unusually many values for its size");
  }
};

// ---- small members, checked with Node -------------------------------------------------

BandwidthState readBandwidth(const Node& n) {
  n.requireObject();
  BandwidthState b;
  const Node s = n.at("inv_bandwidth");
  if (s.arraySize(kObsDim) != kObsDim) s.fail("expected " + std::to_string(kObsDim) + " numbers");
  for (int k = 0; k < kObsDim; ++k) {
    const Node e = s.at(static_cast<std::size_t>(k));
    const double v = e.number();
    if (!(v > 0)) e.fail("inverse bandwidth must be > 0");
    b.s[k] = e.number(kMinInvBandwidth, kMaxInvBandwidth);
  }
  b.tuned_at = static_cast<std::size_t>(n.integerOr("tuned_at", 0, 0, 1'000'000'000));
  b.fixed = n.booleanOr("fixed", false);
  return b;
}

std::vector<double> readNumbers(const Node& n, std::size_t max, double lo, double hi) {
  const std::size_t sz = n.arraySize(max);
  std::vector<double> v(sz);
  for (std::size_t i = 0; i < sz; ++i) v[i] = n.at(i).number(lo, hi);
  return v;
}

LearnerConfig readConfig(const Node& n, int& keep_full) {
  using L = TuningSettingLimits;
  n.requireObject();
  LearnerConfig c;
  if (n.has("kappas")) {
    c.support.kappas = readNumbers(n.at("kappas"), 16, 0, 1e6);
    if (c.support.kappas.empty()) n.at("kappas").fail("needs at least one kappa");
    for (std::size_t i = 1; i < c.support.kappas.size(); ++i)
      if (!(c.support.kappas[i] > c.support.kappas[i - 1])) n.at("kappas").at(i).fail("kappas must increase");
  }
  c.support.strong_kappa = n.numberOr("strong_kappa", c.support.strong_kappa, 0, 1e6);
  c.support.bins = static_cast<int>(n.integerOr("support_bins", c.support.bins, 1, 100000));
  c.k_select = static_cast<int>(n.integerOr("k_select", c.k_select, 1, L::kMaxKSelect));
  c.tuning.folds = static_cast<int>(n.integerOr("cv_folds", c.tuning.folds, L::kMinFolds, L::kMaxFolds));
  c.tuning.max_points = static_cast<std::size_t>(n.integerOr("tune_max_points", static_cast<long long>(c.tuning.max_points),
                                                             L::kMinPoints, L::kMaxPoints));
  if (n.has("tune_global_grid"))
    c.tuning.global_grid = readNumbers(n.at("tune_global_grid"), L::kMaxGridValues, L::kMinGridValue, L::kMaxGridValue);
  if (n.has("tune_dim_factors"))
    c.tuning.dim_factors = readNumbers(n.at("tune_dim_factors"), L::kMaxDimFactors, L::kMinDimFactor, L::kMaxDimFactor);
  if (c.tuning.global_grid.empty()) n.at("tune_global_grid").fail("needs at least one value");
  c.tuning.sweeps = static_cast<int>(n.integerOr("tune_sweeps", c.tuning.sweeps, 0, L::kMaxSweeps));
  const std::size_t candidates = c.tuning.global_grid.size() + static_cast<std::size_t>(c.tuning.sweeps) * kObsDim *
                                                                    c.tuning.dim_factors.size();
  if (candidates > L::kMaxCandidates)
    n.fail("tune_global_grid, tune_sweeps and tune_dim_factors ask the tuning search to try " +
           std::to_string(c.tuning.global_grid.size()) + " + " + std::to_string(c.tuning.sweeps) + " x 6 x " +
           std::to_string(c.tuning.dim_factors.size()) + " = " + std::to_string(candidates) +
           " candidate bandwidths, more than the limit of " + std::to_string(L::kMaxCandidates) +
           " (which keeps re-tuning at load within seconds)");
  c.retune_growth = n.numberOr("retune_growth", c.retune_growth, 0, 1e6);
  keep_full = static_cast<int>(n.integerOr("keep_full_traces", keep_full, 0, 1'000'000));
  if (n.has("limits")) {
    const Node l = n.at("limits");
    l.requireObject();
    c.limits.v_min = l.numberOr("v_min", c.limits.v_min, -100, 100);
    c.limits.v_max = l.numberOr("v_max", c.limits.v_max, -100, 100);
    c.limits.omega_min = l.numberOr("omega_min", c.limits.omega_min, -100, 100);
    c.limits.omega_max = l.numberOr("omega_max", c.limits.omega_max, -100, 100);
    if (!(c.limits.v_min < c.limits.v_max)) l.fail("v_min must be less than v_max");
    if (!(c.limits.omega_min < c.limits.omega_max)) l.fail("omega_min must be less than omega_max");
  }
  if (n.has("operators")) {
    const Node o = n.at("operators");
    o.requireObject();
    c.operators.static_rot = o.numberOr("static_rot", c.operators.static_rot, 0, 100);
    c.operators.static_tr = o.numberOr("static_tr", c.operators.static_tr, 0, 100);
    c.operators.fraction = o.numberOr("fraction", c.operators.fraction, 0, 1);
    c.operators.ramp_fraction = o.numberOr("ramp_fraction", c.operators.ramp_fraction, 0, 1);
  }
  return c;
}

// ---- dataset points ---------------------------------------------------------------------

// One point: [v, omega, a, b, c, d, target_v, target_omega, kind, op, param, run].
class PointRow final : public JsonHandler {
 public:
  explicit PointRow(std::vector<DataPoint>*& out) : out_(out), cell_(*this) {}
  const char* expects() const override { return "an array"; }
  void beginArray(JsonReader&) override { p_ = DataPoint{Obs::Zero(), Act::Zero(), {}}; }
  JsonHandler& element(JsonReader& r, std::size_t i) override {
    if (i >= 12) r.fail(kPointHelp);
    col_ = i;
    return cell_;
  }
  void endArray(JsonReader& r, std::size_t n) override {
    if (n != 12) r.fail(kPointHelp);
    if (p_.origin.kind == OriginKind::Operator && !validOperator(p_.origin.op, p_.origin.param))
      throw LoadError(r.pointer() + "/9", "invalid operator " + std::to_string(p_.origin.op) + " with parameter " +
                                              std::to_string(p_.origin.param));
    out_->push_back(p_);
  }

 private:
  struct Cell final : JsonHandler {
    explicit Cell(PointRow& row) : row(row) {}
    PointRow& row;
    const char* expects() const override { return row.col_ >= 8 ? "an integer" : "a number"; }
    void scalar(JsonReader& r, json&& v) override { row.cell(r, v); }
  };
  void cell(JsonReader& r, const json& v) {
    const auto ptr = [&] { return r.pointer(); };
    switch (col_) {
      case 6: case 7: p_.a[static_cast<int>(col_ - 6)] = Node::number(v, -kMaxAbsValue, kMaxAbsValue, ptr); break;
      case 8: p_.origin.kind = static_cast<OriginKind>(Node::integer(v, 0, 2, ptr)); break;
      case 9: p_.origin.op = static_cast<int>(Node::integer(v, -1, 8, ptr)); break;
      case 10: p_.origin.param = static_cast<int>(Node::integer(v, -1, 2, ptr)); break;
      case 11: p_.origin.run = static_cast<int>(Node::integer(v, -1, 1'000'000'000, ptr)); break;
      default: p_.z[static_cast<int>(col_)] = Node::number(v, -kMaxAbsValue, kMaxAbsValue, ptr);
    }
  }
  std::vector<DataPoint>*& out_;
  Cell cell_;
  DataPoint p_;
  std::size_t col_ = 0;
};

class Points final : public JsonHandler {
 public:
  Points(const SessionLimits& lim, Budget& budget) : lim_(lim), budget_(budget), row_(out_) {}
  Points& into(std::vector<DataPoint>& out) { return out_ = &out, *this; }
  const char* expects() const override { return "an array"; }
  void beginArray(JsonReader&) override { out_->clear(); }
  JsonHandler& element(JsonReader& r, std::size_t i) override {
    if (i >= lim_.max_points)
      r.fail("has more than the limit of " + std::to_string(lim_.max_points) + " points per dataset");
    budget_.take(r, sizeof(DataPoint));
    return row_;
  }

 private:
  const SessionLimits& lim_;
  Budget& budget_;
  std::vector<DataPoint>* out_ = nullptr;
  PointRow row_;
};

class DatasetEntry final : public JsonHandler {
 public:
  DatasetEntry(Session& s, const SessionLimits& lim, Budget& b) : s_(s), points_(lim, b), dom_(kSmallElements, kSmallValues) {}
  const char* expects() const override { return "an object"; }
  void beginObject(JsonReader&) override {
    s_.datasets.emplace_back();
    meta_ = json::object();
    has_points_ = false;
  }
  JsonHandler& member(JsonReader&, const std::string& key) override {
    if (key == "points") return has_points_ = true, points_.into(s_.datasets.back().points);
    if (key == "name" || key == "bandwidth") return dom_.into(meta_[key]);
    return skipHandler();
  }
  void endObject(JsonReader& r) override {
    const Node d(meta_, r.pointer());
    s_.datasets.back().name = d.at("name").string();
    if (!has_points_) d.fail("missing required field \"points\"");
    s_.bandwidths.push_back(d.has("bandwidth") ? readBandwidth(d.at("bandwidth")) : BandwidthState{});
  }

 private:
  Session& s_;
  Points points_;
  JsonDomHandler dom_;
  json meta_;
  bool has_points_ = false;
};

class Datasets final : public JsonHandler {
 public:
  explicit Datasets(DatasetEntry& entry) : entry_(entry) {}
  const char* expects() const override { return "an array"; }
  void beginArray(JsonReader&) override {}
  JsonHandler& element(JsonReader& r, std::size_t i) override {
    if (i >= kMaxDatasets) r.fail("has more than " + std::to_string(kMaxDatasets) + " datasets");
    return entry_;
  }

 private:
  DatasetEntry& entry_;
};

// ---- traces -----------------------------------------------------------------------------

enum Column { X, Y, Theta, T, Selected, Level, Strong, Nn, Progress, Z, A, kColumns };
constexpr const char* kColumnNames[kColumns] = {"x", "y", "theta", "t", "selected", "support_level",
                                                "strong", "nn_distance", "progress", "z", "a"};
constexpr int width(int c) { return c == Z ? kObsDim : c == A ? kActDim : 1; }

// The columns of one trace. The first column to arrive is kept in a flat buffer; its length
// fixes the number of steps, and every later column is written straight into the steps.
class Trace final : public JsonHandler {
 public:
  Trace(const SessionLimits& lim, Budget& b) : lim_(lim), budget_(b), cell_(*this), row_(*this) {}
  Trace& into(std::vector<TraceStep>& out) { return out_ = &out, *this; }
  unsigned present() const { return present_; }
  int maxSelected() const { return max_selected_; }
  int maxLevel() const { return max_level_; }
  const char* expects() const override { return "an object"; }
  void beginObject(JsonReader&) override {
    present_ = 0, first_ = -1, max_selected_ = -1, max_level_ = 0;
    out_->clear();
  }
  JsonHandler& member(JsonReader&, const std::string& key) override {
    for (int c = 0; c < kColumns; ++c)
      if (key == kColumnNames[c]) return col_ = c, present_ |= 1u << c, column_;
    return skipHandler();
  }

 private:
  // One column: an array of steps.
  struct ColumnArray final : JsonHandler {
    explicit ColumnArray(Trace& t) : t(t) {}
    Trace& t;
    const char* expects() const override { return "an array"; }
    void beginArray(JsonReader&) override {
      if (t.first_ < 0) t.flat_.clear();
    }
    JsonHandler& element(JsonReader& r, std::size_t i) override { return t.step(r, i); }
    void endArray(JsonReader& r, std::size_t n) override { t.endColumn(r, n); }
  } column_{*this};
  // A scalar entry of a column, or one number of a z / a row.
  struct Cell final : JsonHandler {
    explicit Cell(Trace& t) : t(t) {}
    Trace& t;
    const char* expects() const override {
      return t.col_ == Selected || t.col_ == Level || t.col_ == Strong ? "an integer" : "a number";
    }
    void scalar(JsonReader& r, json&& v) override { t.value(r, v); }
  };
  // A z or a row: an array of width(col_) numbers.
  struct Row final : JsonHandler {
    explicit Row(Trace& t) : t(t) {}
    Trace& t;
    const char* expects() const override { return "an array"; }
    void beginArray(JsonReader&) override {}
    JsonHandler& element(JsonReader& r, std::size_t k) override {
      if (k >= static_cast<std::size_t>(width(t.col_))) t.badRow(r);
      t.k_ = static_cast<int>(k);
      return t.cell_;
    }
    void endArray(JsonReader& r, std::size_t n) override {
      if (n != static_cast<std::size_t>(width(t.col_))) t.badRow(r);
    }
  };

  [[noreturn]] void badRow(JsonReader& r) { r.fail("expected " + std::to_string(width(col_)) + " numbers"); }

  JsonHandler& step(JsonReader& r, std::size_t i) {
    if (first_ >= 0 && i >= out_->size())
      r.fail("has more entries than \"" + std::string(kColumnNames[first_]) + "\" (" + std::to_string(out_->size()) + ")");
    if (i >= lim_.max_steps) r.fail("has more than the limit of " + std::to_string(lim_.max_steps) + " steps per trace");
    i_ = i;
    k_ = 0;
    return width(col_) == 1 ? static_cast<JsonHandler&>(cell_) : row_;
  }

  void value(JsonReader& r, const json& v) {
    const auto ptr = [&] { return r.pointer(); };
    double x = 0;
    switch (col_) {
      case T: x = Node::number(v, 0, 1e300, ptr); break;
      case Nn: x = Node::number(v, 0, 1e300, ptr); break;
      case Selected: x = static_cast<double>(Node::integer(v, -1, static_cast<long long>(kMaxDatasets) - 1, ptr)); break;
      case Level: x = static_cast<double>(Node::integer(v, 0, 16, ptr)); break;
      case Strong: x = static_cast<double>(Node::integer(v, 0, 1, ptr)); break;
      case Z: case A: x = Node::number(v, -kMaxAbsValue, kMaxAbsValue, ptr); break;
      default: x = Node::number(v, -1e300, 1e300, ptr);
    }
    if (col_ == Selected) max_selected_ = std::max(max_selected_, static_cast<int>(x));
    if (col_ == Level) max_level_ = std::max(max_level_, static_cast<int>(x));
    if (first_ < 0) flat_.push_back(x);
    else store((*out_)[i_], col_, k_, x);
  }

  static void store(TraceStep& s, int col, int k, double x) {
    switch (col) {
      case X: s.x = x; break;
      case Y: s.y = x; break;
      case Theta: s.theta = x; break;
      case T: s.t = x; break;
      case Selected: s.selected = static_cast<int>(x); break;
      case Level: s.support_level = static_cast<int>(x); break;
      case Strong: s.strong = x != 0; break;
      case Nn: s.nn_distance = x; break;
      case Progress: s.progress = x; break;
      case Z: s.z[k] = x; break;
      case A: s.a[k] = x; break;
    }
  }

  void endColumn(JsonReader& r, std::size_t n) {
    if (first_ >= 0) {
      if (n != out_->size())
        r.fail("has " + std::to_string(n) + " entries, \"" + kColumnNames[first_] + "\" has " +
               std::to_string(out_->size()));
      return;
    }
    budget_.take(r, n * sizeof(TraceStep));
    first_ = col_;
    out_->resize(n);
    const int w = width(col_);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < w; ++k) store((*out_)[i], col_, k, flat_[i * static_cast<std::size_t>(w) + static_cast<std::size_t>(k)]);
    flat_.clear();
    flat_.shrink_to_fit();
  }

  const SessionLimits& lim_;
  Budget& budget_;
  std::vector<TraceStep>* out_ = nullptr;
  std::vector<double> flat_;
  Cell cell_;
  Row row_;
  int col_ = 0, first_ = -1, k_ = 0, max_selected_ = -1, max_level_ = 0;
  std::size_t i_ = 0;
  unsigned present_ = 0;
};

// ---- history ----------------------------------------------------------------------------

class FeedbackEntry final : public JsonHandler {
 public:
  explicit FeedbackEntry(Budget& b) : budget_(b), dom_(kSmallElements, 1000) {}
  FeedbackEntry& into(std::vector<FeedbackRecord>& out) { return out_ = &out, *this; }
  const char* expects() const override { return "an object"; }
  void beginObject(JsonReader&) override { item_ = json::object(); }
  JsonHandler& member(JsonReader&, const std::string& key) override { return dom_.into(item_[key]); }
  void endObject(JsonReader& r) override {
    const Node f(item_, r.pointer());
    FeedbackRecord rec;
    rec.item.first = static_cast<int>(f.at("first").integer(0, 1'000'000'000));
    rec.item.last = static_cast<int>(f.at("last").integer(0, 1'000'000'000));
    if (rec.item.last < rec.item.first) f.at("last").fail("segment ends before it starts");
    rec.item.credit = f.at("credit").boolean();
    rec.item.op = static_cast<int>(f.at("op").integer(-1, 8));
    rec.item.param = static_cast<int>(f.at("param").integer(-1, 2));
    if (!rec.item.credit && !validOperator(rec.item.op, rec.item.param)) f.at("op").fail("invalid operator");
    const Node added = f.at("added");
    const std::size_t na = added.arraySize(kMaxDatasets);
    for (std::size_t q = 0; q < na; ++q) rec.added.push_back(static_cast<std::size_t>(added.at(q).integer(0, 1'000'000'000)));
    budget_.take(r, sizeof(FeedbackRecord) + na * sizeof(std::size_t));
    out_->push_back(std::move(rec));
  }

 private:
  Budget& budget_;
  JsonDomHandler dom_;
  json item_;
  std::vector<FeedbackRecord>* out_ = nullptr;
};

class FeedbackList final : public JsonHandler {
 public:
  FeedbackList(const SessionLimits& lim, FeedbackEntry& e) : lim_(lim), entry_(e) {}
  const char* expects() const override { return "an array"; }
  void beginArray(JsonReader&) override {}
  JsonHandler& element(JsonReader& r, std::size_t i) override {
    if (i >= lim_.max_feedback)
      r.fail("has more than the limit of " + std::to_string(lim_.max_feedback) + " feedback items per run");
    return entry_;
  }

 private:
  const SessionLimits& lim_;
  FeedbackEntry& entry_;
};

// What the root's final checks need from each run.
struct RunFacts {
  int max_selected = -1, max_level = 0;
  std::size_t max_added = 0;
};

class RunEntry final : public JsonHandler {
 public:
  RunEntry(Session& s, std::vector<RunFacts>& facts, const SessionLimits& lim, Budget& b)
      : s_(s), facts_(facts), trace_(lim, b), entry_(b), feedback_(lim, entry_), dom_(kSmallElements, 1000) {}
  const char* expects() const override { return "an object"; }
  void beginObject(JsonReader&) override {
    rec_ = RunRecord{};
    meta_ = json::object();
    has_trace_ = has_feedback_ = false;
  }
  JsonHandler& member(JsonReader&, const std::string& key) override {
    if (key == "trace") return has_trace_ = true, trace_.into(rec_.trace);
    if (key == "feedback") {
      has_feedback_ = true;
      entry_.into(rec_.feedback);
      return feedback_;
    }
    static const std::set<std::string> kScalars = {"id", "kind", "phase", "policy", "region", "seed", "outcome",
                                                   "completion", "duration", "speed_mean", "full_trace"};
    if (kScalars.count(key)) return dom_.into(meta_[key]);
    return skipHandler();
  }
  void endObject(JsonReader& r) override {
    const Node h(meta_, r.pointer());
    RunRecord& rr = rec_;
    rr.id = static_cast<int>(h.at("id").integer(0, 1'000'000'000));
    if (!parseRunKind(h.at("kind").string(), rr.kind)) h.at("kind").fail("expected \"practice\" or \"demo\"");
    rr.phase = static_cast<int>(h.at("phase").integer(1, 2));
    rr.policy = h.at("policy").string();
    rr.course = CourseId::parse(h.stringOr("region", ""));
    rr.seed = h.at("seed").unsignedInteger();
    if (!parseOutcome(h.at("outcome").string(), rr.outcome)) h.at("outcome").fail("unknown outcome");
    rr.completion = h.at("completion").number(0, 100);
    rr.duration = h.at("duration").number(0);
    rr.speed_mean = h.at("speed_mean").number(0);
    rr.full_trace = h.booleanOr("full_trace", true);
    if (!has_feedback_) h.fail("missing required field \"feedback\"");
    if (!has_trace_) h.fail("missing required field \"trace\"");
    const std::string tp = r.pointer() + "/trace";
    for (int c = 0; c < (rr.full_trace ? kColumns : Z); ++c)
      if (!(trace_.present() & (1u << c))) throw LoadError(tp, "missing required field \"" + std::string(kColumnNames[c]) + "\"");
    if (!rr.full_trace)  // z and a are not kept for such runs, even when the file has them
      for (auto& st : rr.trace) st.z.setZero(), st.a.setZero();
    RunFacts f;
    f.max_selected = trace_.maxSelected(), f.max_level = trace_.maxLevel();
    for (const auto& fb : rr.feedback) {
      if (fb.item.last >= static_cast<int>(rr.trace.size()) && !rr.trace.empty())
        throw LoadError(r.pointer() + "/feedback", "a segment ends past the run's last step");
      f.max_added = std::max(f.max_added, fb.added.size());
    }
    facts_.push_back(f);
    s_.history.push_back(std::move(rec_));
  }

 private:
  Session& s_;
  std::vector<RunFacts>& facts_;
  Trace trace_;
  FeedbackEntry entry_;
  FeedbackList feedback_;
  JsonDomHandler dom_;
  RunRecord rec_;
  json meta_;
  bool has_trace_ = false, has_feedback_ = false;
};

class History final : public JsonHandler {
 public:
  History(const SessionLimits& lim, RunEntry& e) : lim_(lim), entry_(e) {}
  const char* expects() const override { return "an array"; }
  void beginArray(JsonReader&) override {}
  JsonHandler& element(JsonReader& r, std::size_t i) override {
    if (i >= lim_.max_runs) r.fail("has more than the limit of " + std::to_string(lim_.max_runs) + " runs");
    return entry_;
  }

 private:
  const SessionLimits& lim_;
  RunEntry& entry_;
};

// ---- root -------------------------------------------------------------------------------

class Root final : public JsonHandler {
 public:
  Root(const SessionLimits& lim, std::size_t input_bytes)
      : lim_(lim),
        dataset_(s_, lim, budget_),
        datasets_(dataset_),
        run_(s_, facts_, lim, budget_),
        history_(lim, run_),
        dom_(kSmallElements, kSmallValues) {
    budget_.limit = 2 * input_bytes + (std::size_t(48) << 20);
  }
  Session take() { return std::move(s_); }
  const char* expects() const override { return "an object"; }
  void beginObject(JsonReader&) override {}
  JsonHandler& member(JsonReader&, const std::string& key) override {
    if (key == "datasets") return seen_datasets_ = true, datasets_;
    if (key == "history") return seen_history_ = true, history_;
    static const std::set<std::string> kSmall = {"format", "version", "track_file", "track", "settings", "primitives",
                                                 "phase", "next_id", "selection_bandwidth"};
    if (kSmall.count(key)) return dom_.into(meta_[key]);
    return skipHandler();
  }
  void endObject(JsonReader&) override {
    finished_ = true;
    finish();
  }
  bool finished() const { return finished_; }

 private:
  void finish();

  const SessionLimits& lim_;
  Session s_;
  Budget budget_;
  std::vector<RunFacts> facts_;
  DatasetEntry dataset_;
  Datasets datasets_;
  RunEntry run_;
  History history_;
  JsonDomHandler dom_;
  json meta_ = json::object();
  bool seen_datasets_ = false, seen_history_ = false, finished_ = false;
};

void checkFormatAndVersion(const Node& n) {
  if (n.at("format").string() != "scaffold-session")
    n.at("format").fail("not a Scaffold session (expected \"scaffold-session\")");
  // Only version 1 exists: nothing to migrate yet.
  const Node v = n.at("version");
  const json& j = v.raw();
  if (!j.is_number_integer()) v.fail(std::string("expected an integer, found ") + j.type_name());
  const bool positive = j.is_number_unsigned() ? j.get<unsigned long long>() >= 1 : j.get<long long>() >= 1;
  if (positive && (j.is_number_unsigned() ? j.get<unsigned long long>() : static_cast<unsigned long long>(j.get<long long>())) >
                      static_cast<unsigned long long>(kSessionVersion))
    v.fail("written by a newer Scaffold (session format version " + j.dump() + "; this program reads version " +
           std::to_string(kSessionVersion) + "): update Scaffold to open it");
  if (!positive) v.fail("unknown session format version " + j.dump());
}

void Root::finish() {
  const Node n(meta_, "");
  checkFormatAndVersion(n);
  Session& s = s_;
  s.track_file = n.stringOr("track_file", "");
  n.at("track").requireObject();
  s.track = std::move(meta_["track"]);
  s.config = readConfig(n.at("settings"), s.keep_full_traces);
  const Node prim = n.at("primitives");
  const std::size_t np = prim.arraySize(lim_.max_primitives);
  if (np == 0) prim.fail("needs at least one primitive");
  s.primitives.clear();
  for (std::size_t i = 0; i < np; ++i) {
    const std::string name = prim.at(i).string();
    if (name.empty() || name.find('.') != std::string::npos)
      prim.at(i).fail("primitive names must be non-empty and have no '.'");
    for (const auto& o : s.primitives)
      if (o == name) prim.at(i).fail("duplicate primitive " + quoteForMessage(name));
    s.primitives.push_back(name);
  }
  s.phase = static_cast<int>(n.integerOr("phase", 1, 1, 2));
  if (n.has("selection_bandwidth")) s.selection = readBandwidth(n.at("selection_bandwidth"));
  if (!seen_datasets_) n.fail("missing required field \"datasets\"");
  if (s.datasets.size() != 2 * np)
    throw LoadError("/datasets", "expected " + std::to_string(2 * np) +
                                     " datasets (each primitive and its feedback set), found " +
                                     std::to_string(s.datasets.size()));
  for (std::size_t j = 0; j < 2 * np; ++j) {
    const std::string expect = j < np ? s.primitives[j] : s.primitives[j - np] + ".feedback";
    if (s.datasets[j].name != expect)
      throw LoadError("/datasets/" + std::to_string(j) + "/name",
                      "expected dataset " + quoteForMessage(expect) + ", found " + quoteForMessage(s.datasets[j].name));
  }
  if (!seen_history_) n.fail("missing required field \"history\"");

  // References: every run id once, ids below next_id (the next run gets next_id), trace and
  // feedback entries naming datasets and support levels that exist.
  const int nd = static_cast<int>(2 * np), levels = static_cast<int>(s.config.support.kappas.size());
  std::set<int> ids;
  int max_id = 0;
  for (std::size_t i = 0; i < s.history.size(); ++i) {
    const std::string hp = "/history/" + std::to_string(i);
    const RunRecord& r = s.history[i];
    if (!ids.insert(r.id).second) throw LoadError(hp + "/id", "run id " + std::to_string(r.id) + " appears twice");
    max_id = std::max(max_id, r.id);
    if (facts_[i].max_selected >= nd)
      throw LoadError(hp + "/trace/selected", "dataset index " + std::to_string(facts_[i].max_selected) +
                                                  " does not exist (the session has " + std::to_string(nd) + ")");
    if (facts_[i].max_level > levels)
      throw LoadError(hp + "/trace/support_level", "support level " + std::to_string(facts_[i].max_level) +
                                                       " is beyond the " + std::to_string(levels) + " kappas");
    if (facts_[i].max_added > static_cast<std::size_t>(nd))
      throw LoadError(hp + "/feedback", "\"added\" counts more datasets than the session's " + std::to_string(nd));
  }
  for (std::size_t j = 0; j < s.datasets.size(); ++j)
    for (std::size_t i = 0; i < s.datasets[j].points.size(); ++i) {
      const Origin& o = s.datasets[j].points[i].origin;
      max_id = std::max(max_id, o.run);
      if (o.kind != OriginKind::Demo && !ids.count(o.run))
        throw LoadError("/datasets/" + std::to_string(j) + "/points/" + std::to_string(i) + "/11",
                        "the point was made from run " + std::to_string(o.run) + ", which the history does not hold");
    }
  const long long next_id = n.integerOr("next_id", 1, 1, 1'000'000'000);
  if (next_id <= max_id)
    n.at("next_id").fail("next_id " + std::to_string(next_id) + " is not above the largest id in use (" +
                         std::to_string(max_id) + ")");
  s.next_id = static_cast<int>(next_id);
}

// Finds "format" and "version" anywhere among the root's members, skipping the rest: when a
// file fails to load, a newer version or another kind of file is the better explanation.
struct PeekDone {};
class Peek final : public JsonHandler {
 public:
  Peek() : dom_(16, 64) {}
  json meta = json::object();
  const char* expects() const override { return "an object"; }
  void beginObject(JsonReader&) override {}
  JsonHandler& member(JsonReader&, const std::string& key) override {
    if (meta.contains("format") && meta.contains("version")) throw PeekDone{};
    if (key == "format" || key == "version") return dom_.into(meta[key]);
    return skipHandler();
  }

 private:
  JsonDomHandler dom_;
};

template <class Input>
Session read(Input&& in, std::size_t bytes, const SessionLimits& lim, const std::function<void(Peek&)>& peek) {
  Root root(lim, bytes);
  try {
    readJson(std::forward<Input>(in), root);
  } catch (const JsonSyntaxError&) {
    throw;
  } catch (const LoadError&) {
    if (root.finished()) throw;  // format and version were checked first
    Peek p;
    try {
      peek(p);
    } catch (const LoadError&) {
    } catch (const PeekDone&) {
    }
    if (p.meta.contains("format") && p.meta.contains("version")) checkFormatAndVersion(Node(p.meta, ""));
    throw;
  }
  return root.take();
}

}  // namespace

Session sessionFromText(std::string_view text, const SessionLimits& lim) {
  return read(text, text.size(), lim, [&](Peek& p) { readJson(text, p); });
}

Session sessionFromJson(const json& j, const SessionLimits& lim) { return sessionFromText(j.dump(), lim); }

Session loadSession(const std::string& path, const SessionLimits& lim) {
  InputFile f(path, lim.max_bytes);
  try {
    Session s = read(f.stream(), f.size(), lim, [&](Peek& p) {
      InputFile again(path, lim.max_bytes);
      readJson(again.stream(), p);
    });
    f.checkRead();
    return s;
  } catch (const LoadError& e) {
    f.checkRead();
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace scaffold::core
