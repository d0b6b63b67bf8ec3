#include "core/csv.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace scaffold::core;

namespace {
std::string error(const std::string& text, std::size_t cols = 8) {
  std::istringstream in(text);
  try {
    readCsv(in, "data.csv", cols, datasetCsvHeader());
  } catch (const CsvError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Csv, ReadsHeaderCommentsAndRows) {
  std::istringstream in("# comment\nv,omega,a,b,c,d,target_v,target_omega\n1,2,3,4,5,6,7,8\n\n-1e-3, +2,0,0,0,0,0.5,-0.5\n");
  const Dataset d = readDatasetCsv(in, "x.csv", "left", 4);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.points[0].z[5], 6);
  EXPECT_EQ(d.points[1].z[0], -1e-3);
  EXPECT_EQ(d.points[1].z[1], 2);
  EXPECT_EQ(d.points[1].a[1], -0.5);
  EXPECT_EQ(d.points[1].origin.run, 4);
}

TEST(Csv, RejectsBadInputNamingFileAndLine) {
  EXPECT_EQ(error("1,2,3\n"), "data.csv:1: expected 8 columns, found 3");
  EXPECT_EQ(error("1,2,3,4,5,6,7,8\n1,2,x,4,5,6,7,8\n"), "data.csv:2: column 3: \"x\" is not a number");
  EXPECT_EQ(error("1,2,3,4,5,6,7,nan\n"), "data.csv:1: column 8: value is not finite");
  EXPECT_EQ(error("inf,2,3,4,5,6,7,8\n"), "data.csv:1: column 1: value is not finite");
  EXPECT_EQ(error("1,2,3,4,5,6,7,\n"), "data.csv:1: column 8: \"\" is not a number");
  EXPECT_EQ(error("1,2,3,4,5,6,7,8 9\n"), "data.csv:1: column 8: \"8 9\" is not a number");
}

TEST(Csv, ExportReadsBackExactly) {
  Dataset d;
  DataPoint p;
  p.z << 0.1, 1.0 / 3.0, -2.5e-7, 4, 5, 6;
  p.a = Act(2.0 / 3.0, -1e-300);
  d.points.push_back(p);
  std::istringstream in(datasetToCsv(d));
  const Dataset back = readDatasetCsv(in, "e.csv", "x", -1);
  EXPECT_EQ(back.points[0].z, p.z);
  EXPECT_EQ(back.points[0].a, p.a);
}
