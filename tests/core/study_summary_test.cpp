#include "core/study_summary.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/json_util.h"

using namespace scaffold::core;

namespace {
std::string line(const std::string& event, double t, const std::string& more = "") {
  return "{\"event\":\"" + event + "\",\"at\":\"2026-12-24T10:00:0" + std::to_string(static_cast<int>(t) % 10) +
         ".000Z\",\"t\":" + std::to_string(t) + more + "}\n";
}
const std::string kOpened = ",\"format\":\"scaffold-study-log\",\"version\":1";

StudySummary summary(const std::string& text) {
  std::istringstream in(text);
  return summarizeStudyLog(in, "P01.jsonl");
}
}  // namespace

// Two openings of one participant's log, counted by hand: a demonstration kept (4 s from start
// to end), one discarded, a take-over kept (2 s), keys (one ignored), feedback (one suggested),
// an undo and a redo; a line a power cut left unfinished is counted, not fatal.
TEST(StudySummary, CountsWhatTheLogSays) {
  const std::string log =
      line("log_opened", 0, kOpened) + line("demonstration_started", 1) + line("key", 1.5, ",\"key\":\"Up\"") +
      line("key", 2, ",\"key\":\"Up\"") + line("demonstration_ended", 5) +
      line("demonstration_kept", 6, ",\"take_over\":false") + line("step_done", 6.5) + line("demonstration_started", 7) +
      line("demonstration_ended", 8) + line("demonstration_discarded", 8.5, ",\"take_over\":false") +
      line("practice_run", 9) + line("feedback", 9.5, ",\"suggested\":true") + line("feedback", 9.8, ",\"suggested\":false") +
      line("undo", 9.9) + "{\"event\":\"redo\",\"at\":\"2026" + "\n" + line("log_opened", 0, kOpened) +
      line("take_over_started", 1) + line("key", 1.2, ",\"key\":\"Up\",\"ignored\":true") + line("demonstration_ended", 3) +
      line("demonstration_kept", 3.5, ",\"take_over\":true") + line("redo", 4) + line("session_saved", 4.5);
  const StudySummary s = summary(log);
  EXPECT_EQ(s.counts.at("openings"), 2);
  EXPECT_EQ(s.counts.at("demonstrations"), 2);
  EXPECT_EQ(s.counts.at("demonstrations_kept"), 1);
  EXPECT_EQ(s.counts.at("demonstrations_discarded"), 1);
  EXPECT_EQ(s.counts.at("take_overs"), 1);
  EXPECT_EQ(s.counts.at("take_overs_kept"), 1);
  EXPECT_EQ(s.counts.at("keys"), 2);
  EXPECT_EQ(s.counts.at("keys_ignored"), 1);
  EXPECT_EQ(s.counts.at("practice_runs"), 1);
  EXPECT_EQ(s.counts.at("feedback_items"), 2);
  EXPECT_EQ(s.counts.at("feedback_suggested"), 1);
  EXPECT_EQ(s.counts.at("undos"), 1);
  EXPECT_EQ(s.counts.at("redos"), 1);
  EXPECT_EQ(s.counts.at("saves"), 1);
  EXPECT_EQ(s.counts.at("steps_done"), 1);
  EXPECT_EQ(s.unreadable_lines, 1);
  EXPECT_EQ(s.counts.at("unreadable_lines"), 1);
  EXPECT_DOUBLE_EQ(s.window_seconds, 9.9 + 4.5);         // each opening's last t
  EXPECT_DOUBLE_EQ(s.demonstration_seconds, 4 + 1 + 2);  // 1 to 5, 7 to 8, 1 to 3
  EXPECT_EQ(s.first_at, "2026-12-24T10:00:00.000Z");
  EXPECT_EQ(s.last_at, "2026-12-24T10:00:04.000Z");
  const std::string csv = studySummaryCsv({s});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "log,first_at,last_at,window_seconds,demonstration_seconds,openings,demonstrations,demonstrations_kept,"
            "demonstrations_discarded,take_overs,take_overs_kept,take_overs_discarded,keys,keys_ignored,practice_runs,"
            "live_practice_runs,live_take_overs,suggestions_asked,suggestions_chosen,feedback_items,feedback_suggested,"
            "feedback_taken_back,steps_done,steps_cancelled,undos,redos,evaluations,saves,demonstration_steps,unreadable_lines");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1),
            "P01.jsonl,2026-12-24T10:00:00.000Z,2026-12-24T10:00:04.000Z,14.400,7.000,2,2,1,1,1,1,0,2,1,1,0,0,0,0,2,1,0,1,0,1,"
            "1,0,1,0,1\n");
}

TEST(StudySummary, RefusesWhatIsNotAStudyLog) {
  for (const std::string& text : {std::string(""), std::string("{\"version\": 2, \"learner\": {}}\n"),
                                  line("key", 1) + line("log_opened", 0, kOpened),
                                  line("log_opened", 0, ",\"format\":\"scaffold-study-log\",\"version\":9"),
                                  std::string(100000, '[') + "\n",
                                  line("log_opened", 0, ",\"format\":7,\"version\":1")}) {
    try {
      summary(text);
      ADD_FAILURE() << text.substr(0, 60) << " was read";
    } catch (const LoadError& e) {
      const std::string m = e.what();
      EXPECT_TRUE(m.find("not a Scaffold study log") != std::string::npos || m.find("version 9") != std::string::npos) << m;
    }
  }
}

// A step cancelled (Esc while its policies were re-derived) left the session as it was: its
// feedback is not counted. One done is.
TEST(StudySummary, ACancelledStepIsNotCounted) {
  const StudySummary s = summary(line("log_opened", 0, kOpened) + line("feedback", 1, ",\"suggested\":true") +
                                 line("key", 1.5) + line("step_cancelled", 2) + line("feedback", 3, ",\"suggested\":true") +
                                 line("step_done", 4) + line("demonstration_kept", 5, ",\"take_over\":true") +
                                 line("step_failed", 6));
  EXPECT_EQ(s.counts.at("feedback_items"), 1);
  EXPECT_EQ(s.counts.at("feedback_suggested"), 1);
  EXPECT_EQ(s.counts.at("take_overs_kept"), 0);
  EXPECT_EQ(s.counts.at("keys"), 1);  // not a step's
  EXPECT_EQ(s.counts.at("steps_done"), 1);
  EXPECT_EQ(s.counts.at("steps_cancelled"), 1);
}

// The counts of steps are of what the session holds: feedback undone is taken back, redone
// counted again; a practice run undone likewise. Demonstration steps are the simulated 30 Hz
// steps driven (not the wall time, which half speed doubles).
TEST(StudySummary, UndoneStepsAreTakenBackAndRedoneCountedAgain) {
  const std::string step1 = ",\"step\":\"Practice run\",\"step_no\":1", step2 = ",\"step\":\"Credit\",\"step_no\":2";
  const StudySummary s = summary(
      line("log_opened", 0, kOpened) + line("demonstration_started", 1) + line("demonstration_ended", 9, ",\"steps\":120") +
      line("practice_run", 10) + line("step_done", 10, step1) + line("feedback", 11, ",\"suggested\":true") +
      line("step_done", 11, step2) + line("undo", 12, step2) + line("undo", 13, step1) + line("redo", 14, step1));
  EXPECT_EQ(s.counts.at("practice_runs"), 1);   // undone, then redone
  EXPECT_EQ(s.counts.at("feedback_items"), 0);  // undone
  EXPECT_EQ(s.counts.at("feedback_suggested"), 0);
  EXPECT_EQ(s.counts.at("undos"), 2);
  EXPECT_EQ(s.counts.at("redos"), 1);
  EXPECT_EQ(s.counts.at("demonstration_steps"), 120);
  EXPECT_DOUBLE_EQ(s.demonstration_seconds, 8);
}

// A log that undoes one step again and again (hand-made or corrupt) takes it back once.
// Members of the wrong type (a hand-edited or corrupt line) count for nothing; they threw.
TEST(StudySummary, MembersOfTheWrongTypeCountForNothing) {
  const StudySummary s = summary(line("log_opened", 0, kOpened) + line("demonstration_ended", 1, ",\"steps\":\"many\"") +
                                 line("demonstration_ended", 2, ",\"steps\":-5") + line("key", 3, ",\"ignored\":\"yes\""));
  EXPECT_EQ(s.counts.at("demonstration_steps"), 0);
  EXPECT_EQ(s.counts.at("keys"), 1);
}

TEST(StudySummary, AStepIsTakenBackOnceHoweverOftenUndone) {
  const std::string no = ",\"step_no\":1";
  const StudySummary s = summary(line("log_opened", 0, kOpened) + line("feedback", 1) + line("step_done", 2, no) +
                                 line("undo", 3, no) + line("undo", 4, no) + line("redo", 5, no) + line("redo", 6, no));
  EXPECT_EQ(s.counts.at("feedback_items"), 1);
}
