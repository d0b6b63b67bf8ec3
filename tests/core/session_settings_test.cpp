// Settings and bandwidths of a session file (core/session_settings.cpp).
#include <gtest/gtest.h>

#include "session_fixture.h"

using namespace scaffold::core;
using scaffold::test::goodSession;
using scaffold::test::sessionError;
using scaffold::test::sessionTextError;

TEST(SessionSettings, TuningSettingsBeyondTheirLimitsAreRefusedNamingTheSetting) {
  json j = goodSession();
  j["settings"]["tune_global_grid"] = json::array();
  for (int i = 0; i < 20; ++i) j["settings"]["tune_global_grid"].push_back(1.0 + i);
  j["settings"]["tune_sweeps"] = 10;
  j["settings"]["tune_dim_factors"] = {0.25, 0.5, 2};
  EXPECT_EQ(sessionError(j), "");  // 20 + 3 x 10 x 14 = 440 candidates: within the limit
  j["settings"]["tune_dim_factors"] = {0.25, 0.5, 2, 4};
  EXPECT_EQ(sessionError(j), "/settings: tune_global_grid, tune_sweeps and tune_dim_factors ask the tuning search to try 20 + 4 "
                      "x 10 x 14 = 580 candidate bandwidths, more than the limit of 448 (which keeps re-tuning at load "
                      "within seconds)");
  j = goodSession();
  j["settings"]["tune_max_train_points"] = 20001;
  EXPECT_EQ(sessionError(j), "/settings/tune_max_train_points: value 20001 is outside [10, 20000]");
  j = goodSession();
  j["settings"]["tune_min_factor"] = 2.0;
  j["settings"]["tune_max_factor"] = 1.0;
  EXPECT_EQ(sessionError(j), "/settings/tune_max_factor: must not be below tune_min_factor");
  j = goodSession();
  j["settings"]["tune_max_points"] = 1001;
  EXPECT_EQ(sessionError(j), "/settings/tune_max_points: value 1001 is outside [10, 1000]");
  j = goodSession();
  j["settings"]["cv_folds"] = 1000;
  EXPECT_EQ(sessionError(j), "/settings/cv_folds: value 1000 is outside [2, 100]");
  j = goodSession();
  j["settings"]["k_select"] = 17;
  EXPECT_EQ(sessionError(j), "/settings/k_select: value 17 is outside [1, 16]");
  // At least the latest run keeps its full trace: feedback is given on it.
  j = goodSession();
  j["settings"]["keep_full_traces"] = 0;
  EXPECT_EQ(sessionError(j), "/settings/keep_full_traces: value 0 is outside [1, 1000000]");
  j["settings"]["keep_full_traces"] = 1;
  EXPECT_EQ(sessionError(j), "");
}

TEST(SessionSettings, InverseBandwidthsStayInTheSharedRange) {
  scaffold::core::json j = goodSession();
  j["datasets"][1]["bandwidth"] = {{"inv_bandwidth", {1, 1, 1, 1e300, 1, 1}}};
  EXPECT_EQ(sessionError(j), "/datasets/1/bandwidth/inv_bandwidth/3: value 1e+300 is outside [1e-100, 1e+100]");
  j["datasets"][1]["bandwidth"] = {{"inv_bandwidth", {1, 1, 1, 0, 1, 1}}};
  EXPECT_EQ(sessionError(j), "/datasets/1/bandwidth/inv_bandwidth/3: inverse bandwidth must be > 0");
  j["datasets"][1]["bandwidth"] = {{"inv_bandwidth", {1, 1, 1, 1e-90, 1, 1}}, {"tuned_at", 2}, {"fixed", true}};
  EXPECT_EQ(sessionError(j), "");
}
