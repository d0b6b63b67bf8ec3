#include "core/session_history.h"

#include <algorithm>
#include <set>

#include "core/input_limits.h"

namespace scaffold::core {

// Named, not anonymous: HistoryReader::Impl (declared in the header) holds a RunEntry.
namespace history_read {

// ---- traces -----------------------------------------------------------------------------

// Mode is optional (version 1 files lack it); the columns before it are required for every run,
// z and a for runs that keep their full trace.
enum Column { X, Y, Theta, T, Selected, Level, Strong, Nn, Progress, Mode, Z, A, kColumns };
constexpr const char* kColumnNames[kColumns] = {"x", "y", "theta", "t", "selected", "support_level",
                                                "strong", "nn_distance", "progress", "mode", "z", "a"};
constexpr int width(int c) { return c == Z ? kObsDim : c == A ? kActDim : 1; }

// The columns of one trace. The first column to arrive is kept in a flat buffer; its length
// fixes the number of steps, and every later column is written straight into the steps.
class Trace final : public JsonHandler {
 public:
  Trace(const SessionLimits& lim, LoadTally& b) : lim_(lim), budget_(b), cell_(*this), row_(*this) {}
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
      return t.col_ == Selected || t.col_ == Level || t.col_ == Strong || t.col_ == Mode ? "an integer" : "a number";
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
    if (first_ < 0 && budget_.steps + i >= lim_.max_total_steps)
      r.fail("the session's traces hold more than the limit of " + std::to_string(lim_.max_total_steps) +
             " steps (all runs together)");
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
      case Selected: x = static_cast<double>(Node::integer(v, -1, static_cast<long long>(kMaxSessionDatasets) - 1, ptr)); break;
      case Level: x = static_cast<double>(Node::integer(v, 0, 16, ptr)); break;
      case Strong: x = static_cast<double>(Node::integer(v, 0, 1, ptr)); break;
      case Mode: x = static_cast<double>(Node::integer(v, -1, 1, ptr)); break;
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
      case Mode: s.mode = static_cast<ActionMode>(static_cast<int>(x)); break;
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
    budget_.steps += n;
    first_ = col_;
    out_->resize(n);
    const int w = width(col_);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < w; ++k) store((*out_)[i], col_, k, flat_[i * static_cast<std::size_t>(w) + static_cast<std::size_t>(k)]);
    flat_.clear();
    flat_.shrink_to_fit();
  }

  const SessionLimits& lim_;
  LoadTally& budget_;
  std::vector<TraceStep>* out_ = nullptr;
  std::vector<double> flat_;
  Cell cell_;
  Row row_;
  int col_ = 0, first_ = -1, k_ = 0, max_selected_ = -1, max_level_ = 0;
  std::size_t i_ = 0;
  unsigned present_ = 0;
};

// ---- runs ----------------------------------------------------------------------------

std::string utcTime(const Node& n) {
  std::string t = n.string();
  if (const std::string problem = utcTimeProblem(t); !problem.empty()) n.fail(quoteForMessage(t.substr(0, 40)) + " " + problem);
  return t;
}

class FeedbackEntry final : public JsonHandler {
 public:
  explicit FeedbackEntry(LoadTally& b) : budget_(b), dom_(kSmallElements, 1000) {}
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
    const std::size_t na = added.arraySize(kMaxSessionDatasets);
    for (std::size_t q = 0; q < na; ++q) rec.added.push_back(static_cast<std::size_t>(added.at(q).integer(0, 1'000'000'000)));
    rec.suggested = f.booleanOr("suggested", false);
    if (f.has("given_at")) rec.given_at = utcTime(f.at("given_at"));
    budget_.take(r, sizeof(FeedbackRecord) + na * sizeof(std::size_t));
    out_->push_back(std::move(rec));
  }

 private:
  LoadTally& budget_;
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

class RunEntry final : public JsonHandler {
 public:
  RunEntry(std::vector<RunRecord>& runs, std::vector<RunFacts>& facts, const SessionLimits& lim, LoadTally& b)
      : runs_(runs), facts_(facts), trace_(lim, b), entry_(b), feedback_(lim, entry_), dom_(kSmallElements, 1000) {}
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
                                                   "completion", "duration", "speed_mean", "full_trace", "stretch",
                                                   "recorded_at"};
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
    if (h.has("recorded_at")) rr.recorded_at = utcTime(h.at("recorded_at"));
    if (h.has("stretch")) {
      const Node st = h.at("stretch");
      if (rr.kind != RunKind::Demo) st.fail("only a demonstration takes over a stretch of a run");
      rr.stretch_run = static_cast<int>(st.at("run").integer(0, 1'000'000'000));
      rr.stretch_step = static_cast<int>(st.at("step").integer(0, 1'000'000'000));
    }
    if (!has_feedback_) h.fail("missing required field \"feedback\"");
    if (!has_trace_) h.fail("missing required field \"trace\"");
    const std::string tp = r.pointer() + "/trace";
    for (int c = 0; c < (rr.full_trace ? kColumns : Z); ++c)
      if (c != Mode && !(trace_.present() & (1u << c)))
        throw LoadError(tp, "missing required field \"" + std::string(kColumnNames[c]) + "\"");
    if (!(trace_.present() & (1u << Mode))) {  // a version 1 file: a demonstration is teleoperated throughout
      const ActionMode m = rr.kind == RunKind::Demo ? ActionMode::Teleop : ActionMode::Robot;
      for (auto& st : rr.trace) st.mode = m;
    }
    // Time runs forward: a step at or before the one before it has no duration, and every
    // reader that differences t (speeds, the video's clock, exports' dt) would divide by it.
    for (std::size_t i = 1; i < rr.trace.size(); ++i)
      if (!(rr.trace[i].t > rr.trace[i - 1].t))
        throw LoadError(tp + "/t/" + std::to_string(i), "a step's time is not after the step before it's");
    for (const auto& st : rr.trace)
      if (rr.kind == RunKind::Demo && st.mode != ActionMode::Teleop)
        throw LoadError(tp + "/mode", "a demonstration's steps are all teleoperated (-1)");
    if (!rr.full_trace)  // z and a are not kept for such runs, even when the file has them
      for (auto& st : rr.trace) st.z.setZero(), st.a.setZero();
    RunFacts f;
    f.max_selected = trace_.maxSelected(), f.max_level = trace_.maxLevel();
    if (rr.trace.empty() && !rr.feedback.empty())  // read as valid, it failed only on export
      throw LoadError(r.pointer() + "/feedback", "feedback on a run with no steps");
    for (const auto& fb : rr.feedback) {
      if (fb.item.last >= static_cast<int>(rr.trace.size()))
        throw LoadError(r.pointer() + "/feedback", "a segment ends past the run's last step");
      f.max_added = std::max(f.max_added, fb.added.size());
    }
    facts_.push_back(f);
    runs_.push_back(std::move(rec_));
  }

 private:
  std::vector<RunRecord>& runs_;
  std::vector<RunFacts>& facts_;
  Trace trace_;
  FeedbackEntry entry_;
  FeedbackList feedback_;
  JsonDomHandler dom_;
  RunRecord rec_;
  json meta_;
  bool has_trace_ = false, has_feedback_ = false;
};

}  // namespace history_read

struct HistoryReader::Impl {
  Impl(std::vector<RunRecord>& runs, std::vector<RunFacts>& facts, const SessionLimits& lim, LoadTally& b)
      : lim(lim), run(runs, facts, lim, b) {}
  const SessionLimits& lim;
  history_read::RunEntry run;
};

HistoryReader::HistoryReader(std::vector<RunRecord>& runs, std::vector<RunFacts>& facts, const SessionLimits& lim,
                             LoadTally& b)
    : impl_(std::make_unique<Impl>(runs, facts, lim, b)) {}
HistoryReader::~HistoryReader() = default;

JsonHandler& HistoryReader::element(JsonReader& r, std::size_t i) {
  if (i >= impl_->lim.max_runs) r.fail("has more than the limit of " + std::to_string(impl_->lim.max_runs) + " runs");
  return impl_->run;
}

}  // namespace scaffold::core
