#include "app/cli_common.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QRegularExpression>
#include <algorithm>
#include <cctype>
#include <set>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "core/json_util.h"
#include "sim/teacher_settings.h"

namespace scaffold::app {

QString argument(const char* bytes) {
  QString out;
  const auto* b = reinterpret_cast<const unsigned char*>(bytes);
  const std::size_t n = std::strlen(bytes);
  for (std::size_t i = 0; i < n;) {
    const unsigned c = b[i];
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    if (len > 1 && i + len <= n) {
      for (std::size_t k = 1; k < len; ++k) {
        if ((b[i + k] >> 6) != 2) len = 0;
        else cp = (cp << 6) | (b[i + k] & 0x3F);
      }
      // Overlong forms, surrogates and values beyond U+10FFFF are not valid UTF-8.
      const char32_t min = len == 2 ? 0x80 : len == 3 ? 0x800 : 0x10000;
      if (len && (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))) len = 0;
    } else if (len > 1) {
      len = 0;
    }
    if (len == 0) {
      out += QChar(static_cast<char16_t>(0xDC00 + c));
      ++i;
    } else {
      out += QString::fromUcs4(&cp, 1);
      i += len;
    }
  }
  return out;
}

std::string str(const QString& s) {
  std::string out;
  for (qsizetype i = 0; i < s.size(); ++i) {
    const char16_t u = s[i].unicode();
    if (u >= 0xDC80 && u <= 0xDCFF) {  // an escaped byte (see argument())
      out += static_cast<char>(u - 0xDC00);
    } else if (QChar::isHighSurrogate(u) && i + 1 < s.size() && s[i + 1].isLowSurrogate()) {
      out += QString(s.mid(i, 2)).toStdString();
      ++i;
    } else {
      out += QString(QChar(u)).toStdString();
    }
  }
  return out;
}

bool parseOrHelp(QCommandLineParser& p, const QStringList& args, const QString& description, const ArgumentRules& rules) {
  p.setApplicationDescription(description);
  p.addHelpOption();
  if (!p.parse(args)) throw UsageError(str(p.errorText()));
  if (p.isSet("help")) {
    // Qt names the program by its path ("Usage: /usr/local/bin/scaffold [options]"); the usage
    // a person can type is the command's, "scaffold sweep [options]" (args[0]).
    QString help = p.helpText();
    const QString qt_usage = "Usage: " + QCoreApplication::arguments().value(0);
    if (!args.isEmpty() && help.startsWith(qt_usage)) help.replace(0, qt_usage.size(), "Usage: " + args.first());
    std::cout << str(help);
    return false;
  }
  const QStringList extra = p.positionalArguments().mid(rules.positional);
  if (!extra.isEmpty())
    throw UsageError("unexpected argument \"" + str(extra.front()) + "\" (" +
                     (rules.positional == 1 ? std::string("the command takes one file and options") : std::string("the command takes options only")) +
                     ", each option as --name VALUE; a list is one value, as in --seeds 3,4)");
  QStringList seen;
  for (const QString& name : p.optionNames()) {
    if (seen.contains(name) && !rules.repeatable.contains(name))
      throw UsageError("--" + str(name) + " is given more than once; give it once");
    seen << name;
  }
  return true;
}

std::string required(const QCommandLineParser& p, const QString& name) {
  if (!p.isSet(name)) throw UsageError("missing --" + str(name));
  return str(p.value(name));
}

long long integerOption(const QCommandLineParser& p, const QString& name, long long def, long long lo, long long hi) {
  if (!p.isSet(name)) return def;
  bool ok = false;
  const long long v = p.value(name).toLongLong(&ok);
  if (!ok || v < lo || v > hi)
    throw UsageError("--" + str(name) + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got \"" + str(p.value(name)) + "\"");
  return v;
}

std::uint64_t seedOption(const QCommandLineParser& p, const QString& name, std::uint64_t def) {
  if (!p.isSet(name)) return def;
  bool ok = false;
  const qulonglong v = p.value(name).toULongLong(&ok);
  if (!ok) {
    // A string of digits too long for 64 bits is a number, but not a seed this program can hold.
    static const QRegularExpression digits("^\\s*\\+?\\d+\\s*$");
    if (digits.match(p.value(name)).hasMatch())
      throw UsageError("--" + str(name) + " must be at most 18446744073709551615 (2^64 - 1), got \"" + str(p.value(name)) + "\"");
    throw UsageError("--" + str(name) + " must be a non-negative integer, got \"" + str(p.value(name)) + "\"");
  }
  return v;
}

void addKeepTracesOption(QCommandLineParser& p) {
  p.addOption({"keep-traces", "Runs whose full trace (observations, actions) the sessions keep: a number, or \"all\" "
                              "(default 5, at least 1: feedback is given on the latest run's trace; older runs keep their path). For `export --format robomimic`.", "N"});
}

std::optional<int> keepTracesOption(const QCommandLineParser& p) {
  if (!p.isSet("keep-traces")) return std::nullopt;
  if (str(p.value("keep-traces")) == "all") return 1'000'000;  // the session format's limit
  return static_cast<int>(integerOption(p, "keep-traces", 5, 1, 1'000'000));
}

void addProtocolOptions(QCommandLineParser& p) {
  p.addOption({"quick", "Fewer practice runs and 10 evaluation executions (for tests)."});
  p.addOption({"track", "Track file (default: the paper track).", "FILE"});
  p.addOption({"generalise", "Also evaluate the final SF_F on this track (repeatable; default: resources/tracks/tight.json "
                             "and shuffle.json; \"none\" for none).", "FILE"});
  addKeepTracesOption(p);
  p.addOption({"methods", "Teaching methods, comma-separated, among fps, demo, dagger, hgdagger, coach (default fps,demo; "
                          "fps and demo always: the paper's comparison). docs/methods.md.", "LIST"});
  p.addOption({"coach-speed", "coach: the speed its watching teacher aims at, critic (the FPS critic's good speed, "
                              "default) or cruise (the demonstrator's 1.0 m/s, DAgger's wish). docs/methods.md.",
               "critic|cruise"});
  p.addOption({"teacher", "A scripted-teacher setting other than its default, NAME=VALUE (repeatable), e.g. "
                          "take_back=false; docs/teacher.md lists them and results.json records them all.",
               "NAME=VALUE"});
}

void checkPrimitiveRegions(const sim::Track& track, const std::string& path) {
  for (const char* r : {"left", "straight", "right"})
    if (!track.region(r)) throw UsageError(path + ": the protocol needs a region named \"" + r + "\"");
}

ProtocolSetup protocolSetup(const QCommandLineParser& p) {
  ProtocolSetup s;
  s.track_path = p.isSet("track") ? str(p.value("track")) : defaultTrackPath();
  s.track = std::make_unique<sim::Track>(loadTrackOrThrow(s.track_path));
  checkPrimitiveRegions(*s.track, s.track_path);
  s.quick = p.isSet("quick");
  if (const auto k = keepTracesOption(p)) s.keep_full_traces = *k;
  std::set<std::string> named;  // one value per setting: a second would override the first silently
  for (const QString& kv : p.values("teacher")) {
    const std::string text = str(kv);
    const qsizetype eq = kv.indexOf('=');
    // Spaces around the name and the value are not part of them ("patience = 60"), as --seed
    // and --runs read theirs.
    const std::string name = str(kv.left(eq).trimmed()), value = str(kv.mid(eq + 1).trimmed());
    if (eq >= 0 && !named.insert(name).second)
      throw UsageError("--teacher: " + name + " is given more than once; give each setting once");
    const std::string problem =
        eq < 0 ? "\"" + text + "\" is not NAME=VALUE" : sim::setTeacherSetting(s.teacher, name, value);
    if (!problem.empty()) throw UsageError("--teacher: " + problem);
  }
  try {
    s.methods = sim::parseMethods(p.isSet("methods") ? str(p.value("methods")) : "fps,demo");
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--methods: ") + e.what());
  }
  const auto has = [&](sim::Method m) { return std::find(s.methods.begin(), s.methods.end(), m) != s.methods.end(); };
  if (!has(sim::Method::Fps) || !has(sim::Method::Demo))
    throw UsageError("--methods: fps and demo always run (the paper's comparison); add dagger, hgdagger or coach to them");
  if (p.isSet("coach-speed")) {
    const QString v = p.value("coach-speed");
    if (v != "critic" && v != "cruise") throw UsageError("--coach-speed must be critic or cruise, got " + core::quoteForMessage(str(v)));
    if (!has(sim::Method::Coach)) throw UsageError("--coach-speed is for the coach method: add coach to --methods");
    s.coach_critic_speed = v == "critic";
  }
  QStringList gen = p.values("generalise");
  if (gen.isEmpty())
    gen = {QString::fromStdString(resourcePath("resources/tracks/tight.json")),
           QString::fromStdString(resourcePath("resources/tracks/shuffle.json"))};
  if (static_cast<std::size_t>(gen.size()) > kMaxGeneralisationTracks)
    throw UsageError("--generalise: " + std::to_string(gen.size()) + " tracks, more than " +
                     std::to_string(kMaxGeneralisationTracks) + " (each is evaluated on every seed and drawn in the report)");
  s.input_files = {s.track_path};
  if (gen.size() > 1 && gen.contains("none"))
    throw UsageError("--generalise: none and a track together; give none alone (no generalisation), or the tracks");
  for (const QString& g : gen) {
    if (g == "none") continue;
    const std::string path = str(g);
    // The same track twice (by any name) would be evaluated twice and reported once.
    for (std::size_t i = 1; i < s.input_files.size(); ++i)
      if (std::error_code ec; std::filesystem::equivalent(s.input_files[i], path, ec))
        throw UsageError("--generalise: " + path + " is given twice (as " + s.input_files[i] + "); give each track once");
    s.generalisation.push_back(loadTrackOrThrow(path));
    s.input_files.push_back(path);
  }
  return s;
}

sim::ProtocolConfig ProtocolSetup::config(std::uint64_t seed, int jobs) const {
  sim::ProtocolConfig cfg = quick ? sim::ProtocolConfig::quickConfig(seed) : sim::ProtocolConfig{};
  cfg.seed = seed;
  cfg.jobs = jobs;
  cfg.generalisation = generalisation;
  cfg.methods = methods;
  cfg.keep_full_traces = keep_full_traces;
  cfg.teacher = teacher;
  cfg.coach.critic_speed = coach_critic_speed;
  return cfg;
}

core::Session loadSessionOrThrow(const std::string& path) {
  core::Session s;
  try {
    s = core::loadSession(path);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  // The embedded track is part of the session: every command refuses a session whose track is
  // broken (not only those that drive), and before deriving its policies, which can take seconds.
  (void)trackOf(s, path);
  return s;
}

sim::Track trackOf(const core::Session& s, const std::string& session_path) {
  try {
    return sim::Track::fromJson(s.track, session_path, {}, "/track");
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

sim::Track loadTrackOrThrow(const std::string& path) {
  try {
    return sim::Track::load(path);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

int datasetIndexOrThrow(const core::Learner& l, const std::string& name) {
  const int j = l.indexOf(name);
  if (j >= 0) return j;
  std::string names, same;  // `same`: the one that differs only in case ("Left" for left)
  const auto lower = [](std::string t) {
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  for (int k = 0; k < l.datasetCount(); ++k) {
    names += (k ? ", " : "") + l.dataset(k).name;
    if (lower(l.dataset(k).name) == lower(name)) same = l.dataset(k).name;
  }
  throw UsageError("unknown dataset " + core::quoteForMessage(name) +
                   (same.empty() ? "" : " (names are case-sensitive: did you mean " + same + "?)") + " (known: " + names + ")");
}

core::PolicyId policyOption(const QCommandLineParser& p, const core::Learner& l) {
  const std::string name = p.isSet("policy") ? str(p.value("policy")) : core::kScaffoldPolicyName;
  core::PolicyId policy = core::PolicyId::scaffold();
  if (!l.policyNamed(name, policy)) datasetIndexOrThrow(l, name);  // throws, listing the names
  if (!l.hasData(policy))
    throw UsageError(policy.isScaffold() ? "every dataset of the session is empty" : "dataset \"" + name + "\" is empty");
  return policy;
}

core::Learner derivedLearner(const core::Session& s) {
  core::Learner l = core::learnerOf(s);
  l.update();
  if (const std::string note = l.budgetNote(); !note.empty()) std::cerr << "note: " << note << "\n";
  return l;
}

const core::RunRecord* runOption(const QCommandLineParser& p, const core::Session& s) {
  if (p.isSet("run")) {
    const int id = static_cast<int>(integerOption(p, "run", 0, 0, 1'000'000'000));
    for (const auto& r : s.history)
      if (r.id == id) return &r;
    throw UsageError("the session has no run with id " + std::to_string(id));
  }
  const core::RunRecord* run = nullptr;
  for (const auto& r : s.history)
    if (!r.trace.empty()) run = &r;
  return run;
}

std::pair<int, int> sizeOption(const QCommandLineParser& p, int w, int h) {
  if (!p.isSet("size")) return {w, h};
  const QStringList wh = p.value("size").split('x');
  bool ok1 = false, ok2 = false;
  if (wh.size() == 2) w = wh[0].toInt(&ok1), h = wh[1].toInt(&ok2);
  if (!ok1 || !ok2 || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw UsageError("--size must be WxH with 16..8192 pixels each, got \"" + str(p.value("size")) + "\"");
  return {w, h};
}

}  // namespace scaffold::app

