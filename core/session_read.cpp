// Reading a session file in one streaming pass (core/json_stream.h). The bulk - dataset
// points, traces and feedback - is checked and stored as it arrives, so counts are refused at
// the first value beyond a limit and no DOM of it is ever built. The small members (track,
// settings, scalars of each run) are kept as bounded DOMs and checked with Node once their
// object ends. Checks that need the whole file (dataset names against the primitives, ids,
// references) run when the root object ends.
#include <algorithm>
#include <cmath>
#include <functional>
#include <regex>
#include <string_view>
#include <vector>
#include <set>

#include "core/input_file.h"
#include "core/input_limits.h"
#include "core/json_stream.h"
#include "core/session.h"

#include <cmath>
#include "core/session_history.h"
#include "core/session_settings.h"

namespace scaffold::core {

namespace {

constexpr std::size_t kMaxDatasets = kMaxSessionDatasets;
constexpr const char* kPointHelp = "a point needs 12 values: v,omega,a,b,c,d,target_v,target_omega,kind,op,param,run";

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
      case 8: p_.origin.kind = static_cast<OriginKind>(Node::integer(v, 0, 4, ptr)); break;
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
  Points(const SessionLimits& lim, LoadTally& budget) : lim_(lim), budget_(budget), row_(out_) {}
  Points& into(std::vector<DataPoint>& out) { return out_ = &out, *this; }
  const char* expects() const override { return "an array"; }
  void beginArray(JsonReader&) override { out_->clear(); }
  JsonHandler& element(JsonReader& r, std::size_t i) override {
    (void)i;
    if (++budget_.points > lim_.max_points)
      r.fail("the session holds more than the limit of " + std::to_string(lim_.max_points) +
             " points (all datasets together)");
    budget_.take(r, sizeof(DataPoint));
    return row_;
  }

 private:
  const SessionLimits& lim_;
  LoadTally& budget_;
  std::vector<DataPoint>* out_ = nullptr;
  PointRow row_;
};

class DatasetEntry final : public JsonHandler {
 public:
  DatasetEntry(Session& s, const SessionLimits& lim, LoadTally& b) : s_(s), points_(lim, b), dom_(kSmallElements, kSmallValues) {}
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

// ---- root -------------------------------------------------------------------------------

class Root final : public JsonHandler {
 public:
  Root(const SessionLimits& lim, std::size_t input_bytes)
      : lim_(lim),
        dataset_(s_, lim, budget_),
        datasets_(dataset_),
        history_(s_.history, facts_, lim, budget_),
        dom_(kSmallElements, kSmallValues),
        evaluations_dom_(kMaxEvaluations, kMaxEvaluations * 32) {
    budget_.memory_limit = 2 * input_bytes + (std::size_t(48) << 20);
  }
  Session take() { return std::move(s_); }
  const char* expects() const override { return "an object"; }
  void beginObject(JsonReader&) override {}
  // JSON of another shape at the top is some other file: say so, not only what was expected.
  void beginArray(JsonReader& r) override { r.fail("not a Scaffold session (a session is a JSON object, not an array)"); }
  void scalar(JsonReader& r, json&& v) override {
    r.fail(std::string("not a Scaffold session (a session is a JSON object, not a ") + v.type_name() + ")");
  }
  JsonHandler& member(JsonReader&, const std::string& key) override {
    if (key == "datasets") return seen_datasets_ = true, datasets_;
    if (key == "history") return seen_history_ = true, history_;
    if (key == "evaluations") return seen_evaluations_ = true, evaluations_dom_.into(evaluations_);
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
  LoadTally budget_;
  std::vector<RunFacts> facts_;
  DatasetEntry dataset_;
  Datasets datasets_;
  HistoryReader history_;
  JsonDomHandler dom_;
  JsonDomHandler evaluations_dom_;  // its own bounds: a class's rows need not fit the small members'
  json meta_ = json::object();
  json evaluations_;
  bool seen_datasets_ = false, seen_history_ = false, seen_evaluations_ = false, finished_ = false;
};

std::string newerVersionText(const std::string& version) {
  return "written by a newer Scaffold (session format version " + version + "; this program reads version " +
         std::to_string(kSessionVersion) + "): update Scaffold to open it";
}

void checkFormatAndVersion(const Node& n) {
  if (!n.raw().contains("format")) n.fail("not a Scaffold session (it has no \"format\": \"scaffold-session\")");
  if (n.at("format").string() != "scaffold-session")
    n.at("format").fail("not a Scaffold session (expected \"scaffold-session\")");
  const Node v = n.at("version");
  const json& j = v.raw();
  // A whole number beyond 64 bits arrives as a double: still a version, and a newer one.
  if (j.is_number_float() && std::isfinite(j.get<double>()) && j.get<double>() == std::floor(j.get<double>()) &&
      j.get<double>() > kSessionVersion)
    v.fail(newerVersionText(j.dump()));
  if (!j.is_number_integer()) v.fail(std::string("expected an integer, found ") + j.type_name());
  const bool positive = j.is_number_unsigned() ? j.get<unsigned long long>() >= 1 : j.get<long long>() >= 1;
  if (positive && (j.is_number_unsigned() ? j.get<unsigned long long>() : static_cast<unsigned long long>(j.get<long long>())) >
                      static_cast<unsigned long long>(kSessionVersion))
    v.fail(newerVersionText(j.dump()));
  if (!positive) v.fail("unknown session format version " + j.dump());
}

void Root::finish() {
  const Node n(meta_, "");
  checkFormatAndVersion(n);
  Session& s = s_;
  s.track_file = n.stringOr("track_file", "");
  n.at("track").requireObject();
  s.track = std::move(meta_["track"]);
  s.config = readSessionSettings(n.at("settings"), s.keep_full_traces);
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
  if (seen_evaluations_) {
    const Node ev(evaluations_, "/evaluations");
    const std::size_t ne = ev.arraySize(kMaxEvaluations);
    // after_run is not checked against the history: the run may since have been deleted or
    // undone, and a session saved before that undo keeps the lower next_id, so a run of a later
    // opening can carry the same id.
    for (std::size_t i = 0; i < ne; ++i) s.evaluations.push_back(readEvaluation(ev.at(i)));
  }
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

constexpr std::size_t kTailBytes = 256;  // the top level's "version" is the last member Scaffold writes
constexpr std::string_view kFormatValue = "\"scaffold-session\"";
// What newerVersionNote reads of a file: whether it names the session format anywhere, and
// its last bytes.
struct Ends {
  bool names_format = false;
  std::string tail;
};

template <class Input>
Session read(Input&& in, std::size_t bytes, const SessionLimits& lim, const std::function<void(Peek&)>& peek,
             const std::function<Ends()>& ends) {
  Root root(lim, bytes);
  JsonLimits jl;
  jl.max_values = lim.max_values;
  try {
    readJson(std::forward<Input>(in), root, jl);
  } catch (const JsonSyntaxError& e) {
    // JSON this version cannot read, from a newer Scaffold: the update is what to say.
    const Ends x = ends();
    if (const std::string note = x.names_format ? newerVersionNote(x.tail) : ""; !note.empty())
      throw LoadError("/version", note + " (this version cannot read its JSON: " + e.what() + ")");
    throw;
  } catch (const LoadError&) {
    // Format and version were checked first when the root ended; a second pass over more
    // than 64 MiB would double the cost of refusing a large file.
    if (root.finished() || bytes > (std::size_t(64) << 20)) throw;
    Peek p;
    bool whole = false;  // the peek read the whole file: what it did not find is not there
    try {
      peek(p);
      whole = true;
    } catch (const LoadError&) {
    } catch (const PeekDone&) {
    }
    if ((p.meta.contains("format") && p.meta.contains("version")) || (whole && !p.meta.contains("format")))
      checkFormatAndVersion(Node(p.meta, ""));
    throw;
  }
  return root.take();
}

}  // namespace

std::string newerVersionNote(std::string_view tail) {
  static const std::regex version(R"re("version"\s*:\s*([0-9]{1,18})\s*\}\s*$)re");
  std::cmatch m;
  if (!std::regex_search(tail.data(), tail.data() + tail.size(), m, version) || std::stoll(m[1].str()) <= kSessionVersion)
    return "";
  return newerVersionText(m[1].str());
}

Session sessionFromText(std::string_view text, const SessionLimits& lim) {
  return read(text, text.size(), lim, [&](Peek& p) { readJson(text, p); }, [&] {
    return Ends{text.find(kFormatValue) != std::string_view::npos,
                std::string(text.substr(text.size() - std::min(text.size(), kTailBytes)))};
  });
}

Session sessionFromJson(const json& j, const SessionLimits& lim) { return sessionFromText(j.dump(), lim); }

Session loadSession(const std::string& path, const SessionLimits& lim) {
  InputFile f(path, lim.max_bytes);
  try {
    Session s = read(
        f.stream(), f.size(), lim,
        [&](Peek& p) {
          InputFile again(path, lim.max_bytes);
          readJson(again.stream(), p);
        },
        [&] {
          // Read again in chunks (a syntax error is rare; the file is at most max_bytes), the
          // chunks overlapping by the format value's length less one.
          Ends x;
          InputFile again(path, lim.max_bytes);
          std::string window;
          std::vector<char> chunk(std::size_t(1) << 20);
          while (again.stream().read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || again.stream().gcount() > 0) {
            window.append(chunk.data(), static_cast<std::size_t>(again.stream().gcount()));
            x.names_format = x.names_format || window.find(kFormatValue) != std::string::npos;
            window.erase(0, window.size() - std::min(window.size(), std::max(kTailBytes, kFormatValue.size() - 1)));
          }
          x.tail = window.substr(window.size() - std::min(window.size(), kTailBytes));
          return x;
        });
    f.checkRead();
    return s;
  } catch (const LoadError& e) {
    f.checkRead();
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace scaffold::core
