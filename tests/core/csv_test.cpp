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
  // A first line of words that is not the header: said as a header, with the one expected.
  EXPECT_EQ(error("omega,v,a,b,c,d,target_v,target_omega\n1,2,3,4,5,6,7,8\n"),
            "data.csv:1: the header \"omega,v,a,b,c,d,target_v,target_omega\" is not the expected "
            "\"v,omega,a,b,c,d,target_v,target_omega\" (the columns must come in that order)");
  EXPECT_EQ(error("# made by hand\nx,y\n"),
            "data.csv:2: the header \"x,y\" is not the expected \"v,omega,a,b,c,d,target_v,target_omega\" (the "
            "columns must come in that order)");
  // Not a header: a line with a number in it, as before.
  EXPECT_EQ(error("x,2,3,4,5,6,7,8\n"), "data.csv:1: column 1: \"x\" is not a number");
  EXPECT_EQ(error("1,2,3,4,5,6,7,8\nomega,v,a,b,c,d,target_v,target_omega\n"), "data.csv:2: column 1: \"omega\" is not a number");
}

// RFC 4180: a field is quoted only when it holds a comma, a quote or a line break, its quotes
// doubled.
TEST(Csv, TextFieldsAreQuotedOnlyWhenTheyNeedIt) {
  EXPECT_EQ(csvField("left"), "left");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvField("cr\r"), "\"cr\r\"");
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

TEST(Csv, AcceptsAByteOrderMarkAndQuotesCellsSafely) {
  std::istringstream in("\xEF\xBB\xBFv,omega,a,b,c,d,target_v,target_omega\n1,2,3,4,5,6,7,8\n");
  EXPECT_EQ(readDatasetCsv(in, "bom.csv", "left", 0).size(), 1u);
  // A NUL byte and control characters are shown escaped (a NUL would cut the message).
  const std::string nul = std::string("1,2,3,4,5,6,7,8") + '\0' + "9\n";
  EXPECT_EQ(error(nul), "data.csv:1: column 8: \"8\\x009\" is not a number");
  EXPECT_EQ(error("1,2,3,4,5,6,7,\xEF\xBB\xBF" "8\n"), "data.csv:1: column 8: \"\\uFEFF8\" is not a number");
  const std::string longCell(500, '7');
  EXPECT_EQ(error("1,2,3,4,5,6,7,x" + longCell + "\n"),
            "data.csv:1: column 8: \"x" + std::string(59, '7') + "...\" is not a number");
}

TEST(Csv, ValuesBeyondTheSharedRangeAreRefused) {
  // The range every way in accepts (core/input_limits.h): 1e160 once imported fine and made a
  // session that could not be opened.
  EXPECT_EQ(error("1,2,1e160,4,5,6,7,8\n"), "data.csv:1: column 3: value 1e160 is outside the accepted range [-1e6, 1e6]");
  EXPECT_EQ(error("1,2,3,4,5,6,7,1e400\n"), "data.csv:1: column 8: value 1e400 is outside the accepted range [-1e6, 1e6]");
  EXPECT_EQ(error("1,2,3,4,5,6,7,-1000000\n"), "");
  EXPECT_EQ(error("1,2,3,4,5,6,7,1e-320\n"), "");  // subnormal: tiny, not out of range
  // Below the smallest subnormal: not "outside [-1e6, 1e6]", which it is not.
  EXPECT_EQ(error("1,2,3,4,5,6,7,-1e-400\n"),
            "data.csv:1: column 8: value -1e-400 is too small for a double (it would be read as 0); write 0 if that is meant");
}

TEST(Csv, TheLineLimitHoldsWhileReading) {
  // A file without newlines is refused after 1 MB read, not after reading all of it.
  struct Endless : std::streambuf {
    std::size_t served = 0;
    char c = '1';
    int_type underflow() override {
      if (served > 100'000'000) return traits_type::eof();
      ++served;
      setg(&c, &c, &c + 1);
      return c;
    }
  } endless;
  std::istream in(&endless);
  try {
    readCsv(in, "zero.csv", 8, datasetCsvHeader());
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_STREQ(e.what(), "zero.csv:1: line is longer than the limit of 1000000 bytes");
  }
  EXPECT_LE(endless.served, 1'000'002u);
}

TEST(Csv, RowLimit) {
  std::istringstream in("1,2,3,4,5,6,7,8\n1,2,3,4,5,6,7,8\n1,2,3,4,5,6,7,8\n");
  try {
    readDatasetCsv(in, "rows.csv", "left", 0, 2);
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_STREQ(e.what(), "rows.csv:3: more than the limit of 2 rows");
  }
}
