// The feedback export (app/export_feedback_csv.cpp): one row per item with where it was given,
// what it was, the points it added, whether it was a suggestion, and when.
#include "app/export_feedback_csv.h"

#include <gtest/gtest.h>

using namespace scaffold;

TEST(FeedbackCsv, OneRowPerItemWithWhereWhatAndWhen) {
  core::Session s;
  core::RunRecord demo;
  demo.id = 1, demo.kind = core::RunKind::Demo, demo.course = core::CourseId::region("left"), demo.policy = "left";
  core::RunRecord run;
  run.id = 2, run.phase = 2, run.policy = "scaffold", run.course = core::CourseId::full();
  run.recorded_at = "2026-12-24T16:40:00.000Z";
  for (int i = 0; i < 40; ++i) {
    core::TraceStep st;
    st.t = i / 30.0;
    run.trace.push_back(st);
  }
  core::FeedbackRecord op{{30, 39, false, 7, 1}, {0, 0, 4, 0, 0, 6}, true, "2026-12-24T16:40:05.123Z"};
  core::FeedbackRecord credit{{0, 29, true, -1, -1}, {30, 0, 0, 0, 0, 0}, false, ""};
  run.feedback = {op, credit};
  s.history = {demo, run};
  EXPECT_EQ(app::feedbackCsv(s),
            "run_id,course,policy,phase,item,first_step,last_step,t_first,t_last,credit,operator,operator_name,"
            "parameter,parameter_name,points,suggested,given_at,run_recorded_at\n"
            "2,full,scaffold,2,0,30,39,1,1.3,0,7,\"Adjust turn, fractional\",1,tighten,10,1,2026-12-24T16:40:05.123Z,"
            "2026-12-24T16:40:00.000Z\n"
            "2,full,scaffold,2,1,0,29,0,0.96666666666666667,1,-1,,-1,,30,0,,2026-12-24T16:40:00.000Z\n");
}
