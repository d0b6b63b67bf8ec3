// Shared pieces of the headless subcommands: argument parsing with QCommandLineParser,
// loading with clear one-line errors, and the exit-code convention (0 ok, 2 bad input or an
// output that cannot be written, 1 an internal error).
#pragma once
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QStringList>
#include <optional>
#include <stdexcept>
#include <string>

#include <memory>

#include "core/session.h"
#include "sim/protocol.h"
#include "sim/resources.h"
#include "sim/track.h"

namespace scaffold::app {

// Bad input or usage: printed as "scaffold CMD: message", exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
// Tracks `reproduce` and `sweep` evaluate the final policy on (--generalise), at most.
constexpr std::size_t kMaxGeneralisationTracks = 32;

// What a command accepts beyond its options: how many positional arguments at most (the
// command checks the exact number itself), and which options may be given more than once.
struct ArgumentRules {
  int positional = 0;
  QStringList repeatable;
};
// Parses args (args[0] is "scaffold CMD"); handles --help (prints, returns false). UsageError
// for an argument beyond `rules.positional` ("reproduce --quick 7" had run seed 1) and for an
// option given twice that is not repeatable ("--seed 3 --seed 4" had used 4).
bool parseOrHelp(QCommandLineParser& p, const QStringList& args, const QString& description,
                 const ArgumentRules& rules = {});
// Command-line bytes <-> QString without loss: UTF-8, and each byte that is not part of valid
// UTF-8 kept as the lone surrogate U+DC00+byte (as Python's "surrogateescape"), so a file
// name in another encoding still names its file.
QString argument(const char* bytes);
std::string str(const QString& s);
std::string required(const QCommandLineParser& p, const QString& name);
long long integerOption(const QCommandLineParser& p, const QString& name, long long def, long long lo, long long hi);
// --keep-traces N|all: how many runs' full traces a made session keeps (all: the format's limit,
// 1,000,000); nullopt when not given.
void addKeepTracesOption(QCommandLineParser& p);
std::optional<int> keepTracesOption(const QCommandLineParser& p);
std::uint64_t seedOption(const QCommandLineParser& p, const QString& name, std::uint64_t def);

// Files under resources/, found wherever the command is started from (sim/resources.h).
using sim::defaultTrackPath;
using sim::resourcePath;

// The options `reproduce` and `sweep` share (--quick, --track, --generalise) and what they give.
void addProtocolOptions(QCommandLineParser& p);
struct ProtocolSetup {
  std::string track_path;
  std::unique_ptr<sim::Track> track;
  std::vector<sim::Track> generalisation;
  std::vector<std::string> input_files;  // the track and the generalisation tracks, as given
  bool quick = false;
  std::vector<sim::Method> methods;
  int keep_full_traces = 5;
  sim::TeacherConfig teacher;  // the defaults with --teacher NAME=VALUE applied
  bool coach_critic_speed = true;  // --coach-speed critic (default) or cruise
  sim::ProtocolConfig config(std::uint64_t seed, int jobs) const;
};
// UsageError naming the track file when it lacks a region of the primitives (left, straight, right).
void checkPrimitiveRegions(const sim::Track& track, const std::string& path);
ProtocolSetup protocolSetup(const QCommandLineParser& p);  // UsageError for a bad track
// The session at path, its embedded track checked too; UsageError naming the file and place.
core::Session loadSessionOrThrow(const std::string& path);
// The track the session embeds; errors read "SESSION: /track/...: problem".
sim::Track trackOf(const core::Session& s, const std::string& session_path);
sim::Track loadTrackOrThrow(const std::string& path);
// Dataset index by name in a learner; UsageError listing the names if unknown.
int datasetIndexOrThrow(const core::Learner& l, const std::string& name);
// --policy NAME (a dataset's name, or "scaffold", the default) of a learner; UsageError when
// unknown or when the policy has no data.
core::PolicyId policyOption(const QCommandLineParser& p, const core::Learner& l);
// The session's learner with its policies derived.
core::Learner derivedLearner(const core::Session& s);

// --run K: the history run with id K (UsageError if none); without it the latest run with a
// path, or nullptr when the session has none.
const core::RunRecord* runOption(const QCommandLineParser& p, const core::Session& s);
// --size WxH (16..8192 each), or the default.
std::pair<int, int> sizeOption(const QCommandLineParser& p, int w, int h);

int cmdImport(const QStringList& args);
int cmdInspect(const QStringList& args);
int cmdPredict(const QStringList& args);
int cmdExport(const QStringList& args);
int cmdEvaluate(const QStringList& args);
int cmdReproduce(const QStringList& args);
int cmdSoak(const QStringList& args);
int cmdExample(const QStringList& args);
int cmdRender(const QStringList& args);
int cmdVideo(const QStringList& args);
int cmdReference(const QStringList& args);
int cmdSweep(const QStringList& args);
int cmdClone(const QStringList& args);
int cmdStudySummary(const QStringList& args);
int runScreenshot(int argc, char** argv);  // app/gui_main.cpp (offscreen Qt + OSMesa)
// The application object of a headless command (app/gui_main.cpp, app/gui_stub.cpp). One that
// writes figures gets, in a build with the UI, a QApplication on Qt's offscreen platform (no
// display is ever used) with the figure writer installed (app/figures.h); every other command,
// and every command of a build without the UI, a QCoreApplication.
std::unique_ptr<QCoreApplication> headlessApplication(int& argc, char** argv, bool figures);
int runWorkstation(int argc, char** argv);  // app/gui_main.cpp

}  // namespace scaffold::app
