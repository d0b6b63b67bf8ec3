// The command line's shared rules: arguments a command does not take, and options given twice,
// are refused instead of being dropped or overriding the first silently.
#include "app/cli_common.h"

#include <gtest/gtest.h>

#include "app/sweep.h"

using namespace scaffold;

namespace {
// A parser with the options of a small command: --seed N, --generalise FILE (repeatable), --quick.
bool parse(const QStringList& args, const app::ArgumentRules& rules, QCommandLineParser& p) {
  p.addOption({"seed", "Seed.", "N"});
  p.addOption({"generalise", "Track (repeatable).", "FILE"});
  p.addOption({"quick", "Quick."});
  return app::parseOrHelp(p, QStringList{"scaffold test"} + args, "A test command.", rules);
}
std::string refusal(const QStringList& args, const app::ArgumentRules& rules = {}) {
  QCommandLineParser p;
  try {
    parse(args, rules, p);
  } catch (const app::UsageError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CliCommon, AnArgumentTheCommandDoesNotTakeIsRefused) {
  // "--quick 7" meant --seed 7: it had run seed 1 with exit 0.
  EXPECT_EQ(refusal({"--quick", "7"}),
            "unexpected argument \"7\" (the command takes options only, each option as --name VALUE; a list is one "
            "value, as in --seeds 3,4)");
  EXPECT_NE(refusal({"a.json", "b.json"}, {1, {}}).find("unexpected argument \"b.json\" (the command takes one file"),
            std::string::npos);
  EXPECT_EQ(refusal({"a.json", "--quick"}, {1, {}}), "");
  QCommandLineParser p;
  ASSERT_TRUE(parse({"a.json", "--seed", "7"}, {1, {}}, p));
  EXPECT_EQ(p.positionalArguments(), QStringList{"a.json"});
  EXPECT_EQ(p.value("seed"), "7");
}

TEST(CliCommon, AnOptionGivenTwiceIsRefusedUnlessRepeatable) {
  EXPECT_EQ(refusal({"--seed", "3", "--seed", "4"}), "--seed is given more than once; give it once");
  EXPECT_EQ(refusal({"--seed=3", "--seed=3"}), "--seed is given more than once; give it once");
  EXPECT_EQ(refusal({"--quick", "--quick"}), "--quick is given more than once; give it once");
  QCommandLineParser p;
  ASSERT_TRUE(parse({"--generalise", "a.json", "--generalise", "b.json", "--seed", "2"}, {0, {"generalise"}}, p));
  EXPECT_EQ(p.values("generalise"), (QStringList{"a.json", "b.json"}));
}

TEST(CliCommon, ASeedTooLargeIsNamedAsSuch) {
  QCommandLineParser p;
  ASSERT_TRUE(parse({"--seed", "99999999999999999999"}, {}, p));
  try {
    app::seedOption(p, "seed", 1);
    FAIL() << "accepted";
  } catch (const app::UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--seed must be at most 18446744073709551615 (2^64 - 1), got \"99999999999999999999\"");
  }
  QCommandLineParser q;
  ASSERT_TRUE(parse({"--seed", "-3"}, {}, q));
  EXPECT_THROW(
      {
        try {
          app::seedOption(q, "seed", 1);
        } catch (const app::UsageError& e) {
          EXPECT_EQ(std::string(e.what()), "--seed must be a non-negative integer, got \"-3\"");
          throw;
        }
      },
      app::UsageError);
  QCommandLineParser r;
  ASSERT_TRUE(parse({"--seed", "18446744073709551615"}, {}, r));
  EXPECT_EQ(app::seedOption(r, "seed", 1), 18446744073709551615ull);
}

TEST(CliCommon, ASeedListedTwiceIsRefusedNamingTheOption) {
  EXPECT_EQ(app::parseSeeds("1-3,7"), (std::vector<std::uint64_t>{1, 2, 3, 7}));
  EXPECT_EQ(app::parseSeeds("5,2"), (std::vector<std::uint64_t>{2, 5}));
  for (const auto& [spec, message] : std::vector<std::pair<std::string, std::string>>{
           {"3,3", "--seeds: 3 is given more than once"}, {"1-5,3", "--seeds: 3 is given more than once"}}) {
    try {
      app::parseSeeds(spec);
      ADD_FAILURE() << spec << " accepted";
    } catch (const app::UsageError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
  try {
    app::parseSeeds("1,1", "runs");
    ADD_FAILURE() << "accepted";
  } catch (const app::UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--runs: 1 is given more than once");
  }
}

// The protocol's options: a value that would make the protocol fail later is refused up front
// (--keep-traces 0 left no trace to give feedback on, an internal error after the
// demonstrations), and a teacher setting given twice is refused, not decided by the last one.
TEST(CliCommon, ProtocolOptionsThatCannotWorkAreRefusedUpFront) {
  const auto setupError = [](const QStringList& args) -> std::string {
    QCommandLineParser p;
    app::addProtocolOptions(p);
    if (!app::parseOrHelp(p, QStringList{"scaffold test"} + args, "A test command.", {0, {"generalise", "teacher"}}))
      return "help";
    try {
      app::protocolSetup(p);
    } catch (const app::UsageError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(setupError({"--keep-traces", "0", "--generalise", "none"}),
            "--keep-traces must be an integer in [1, 1000000], got \"0\"");
  EXPECT_EQ(setupError({"--keep-traces", "1", "--generalise", "none"}), "");
  EXPECT_EQ(setupError({"--teacher", "lateral_accel=3", "--teacher", "lateral_accel=4", "--generalise", "none"}),
            "--teacher: lateral_accel is given more than once; give each setting once");
  EXPECT_EQ(setupError({"--teacher", "lateral_accel=3", "--teacher", "window=20", "--generalise", "none"}), "");
  // Spaces around a name or value are not part of it: read as --seed reads its value, and a
  // name given twice is the same name with or without them.
  EXPECT_EQ(setupError({"--teacher", "lateral_accel=3", "--teacher", " lateral_accel =4", "--generalise", "none"}),
            "--teacher: lateral_accel is given more than once; give each setting once");
  {
    QCommandLineParser p;
    app::addProtocolOptions(p);
    ASSERT_TRUE(app::parseOrHelp(p, {"scaffold test", "--teacher", " patience = 60 ", "--generalise", "none"}, "A test.",
                                 {0, {"generalise", "teacher"}}));
    EXPECT_EQ(app::protocolSetup(p).teacher.patience, 60);
  }
  // At most 32 generalisation tracks: each is a policy of every seed's results.
  const QString track = QString(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/shuffle.json";
  QStringList many;
  for (int i = 0; i < 33; ++i) many << "--generalise" << track;
  EXPECT_EQ(setupError(many), "--generalise: 33 tracks, more than 32 (each is evaluated on every seed and drawn in the report)");
  // Each track once, by any name: the same one twice was evaluated twice and reported once.
  EXPECT_EQ(setupError({"--generalise", track, "--generalise", QString(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/../tracks/shuffle.json"}),
            "--generalise: " + std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/../tracks/shuffle.json is given twice (as " +
                track.toStdString() + "); give each track once");
  EXPECT_EQ(setupError({"--generalise", "none", "--generalise", track}),
            "--generalise: none and a track together; give none alone (no generalisation), or the tracks");
  EXPECT_EQ(setupError({"--generalise", track, "--generalise", QString(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/tight.json"}), "");
  // The methods: the paper's two always, the others named.
  EXPECT_EQ(setupError({"--methods", "fps,demo,coach", "--generalise", "none"}), "");
  EXPECT_EQ(setupError({"--methods", "fps,coach", "--generalise", "none"}),
            "--methods: fps and demo always run (the paper's comparison); add dagger, hgdagger or coach to them");
  EXPECT_EQ(setupError({"--methods", "fps,demo,bc", "--generalise", "none"}),
            "--methods: unknown method \"bc\" (expected fps, demo, dagger, hgdagger or coach)");
  // COACH's teacher's speed: critic (the default) or cruise, and only with coach taught.
  EXPECT_EQ(setupError({"--coach-speed", "cruise", "--generalise", "none"}),
            "--coach-speed is for the coach method: add coach to --methods");
  EXPECT_EQ(setupError({"--methods", "fps,demo,coach", "--coach-speed", "fast", "--generalise", "none"}),
            "--coach-speed must be critic or cruise, got \"fast\"");
  for (const auto& [value, critic] : std::vector<std::pair<QString, bool>>{{"cruise", false}, {"critic", true}}) {
    QCommandLineParser p;
    app::addProtocolOptions(p);
    ASSERT_TRUE(app::parseOrHelp(p, {"scaffold test", "--methods", "fps,demo,coach", "--coach-speed", value, "--generalise", "none"},
                                 "A test.", {0, {"generalise", "teacher"}}));
    EXPECT_EQ(app::protocolSetup(p).config(1, 1).coach.critic_speed, critic);
  }
}
