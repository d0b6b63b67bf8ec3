#include "core/json_util.h"

#include <gtest/gtest.h>

using namespace scaffold::core;

TEST(JsonUtil, PointersAndProblems) {
  const json j = json::parse(R"({"a": {"b/c": [1, "x", 1e5]}})");
  const Node n(j, "");
  EXPECT_EQ(n.at("a").at("b/c").pointer(), "/a/b~1c");
  EXPECT_EQ(n.at("a").at("b/c").at(0).number(), 1);
  try {
    n.at("a").at("b/c").at(1).number();
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "/a/b~1c/1: expected a number, found string");
  }
  EXPECT_THROW(n.at("a").at("b/c").at(2).number(0, 10), LoadError);
  EXPECT_THROW(n.at("a").at("b/c").at(0).integer(2, 3), LoadError);
  EXPECT_THROW(n.at("missing"), LoadError);
  EXPECT_EQ(n.numberOr("nope", 3.5), 3.5);
}

TEST(JsonUtil, SyntaxErrorsGiveLineAndColumn) {
  try {
    parseJsonText("{\n\"a\": 1,\n\"b\" 2}");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("line 3, column 5: invalid JSON", 0), 0u) << e.what();
  }
}

TEST(JsonUtil, NumberOverflowIsAReportedError) {
  // Found by the session fuzzer: nlohmann throws out_of_range, not parse_error, for this.
  try {
    parseJsonText("{\"seed\": 184467E4073709551615}");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("number overflow"), std::string::npos) << e.what();
  }
}

TEST(JsonUtil, MessagesEscapeWhatATerminalWouldActOn) {
  // C0 controls, DEL, the C1 controls (U+009B is a CSI), a byte-order mark and bytes that are
  // not UTF-8; other text, quotes and backslashes kept as they are.
  EXPECT_EQ(lineForTerminal("a\nb\tc\x1b[0m\x7f \xc2\x9b" "1m \xef\xbb\xbf\xff \"q\" \\ caf\xc3\xa9 \xc2\xa0"),
            "a\\nb\\tc\\x1B[0m\\x7F \\u009B1m \\uFEFF\\xFF \"q\" \\ caf\xc3\xa9 \xc2\xa0");
  EXPECT_EQ(lineForTerminal(std::string(1000, 'x')).size(), 1000u);  // not cut
  EXPECT_EQ(quoteForMessage("say \"\xc2\x85" "\"", 60), "\"say \\\"\\u0085\\\"\"");
  EXPECT_EQ(quoteForMessage("abcdef", 3), "\"abc...\"");
}

TEST(JsonUtil, MessagesEscapeUtf8ThatIsNotWellFormed) {
  // Overlong forms of ESC and of CSI (U+009B), a surrogate and a code point beyond U+10FFFF:
  // every byte escaped. The first and last code points of each length's range kept.
  EXPECT_EQ(lineForTerminal("\xc0\x9b|\xc1\xbf|\xe0\x82\x9b|\xed\xa0\x80|\xf0\x80\x80\x9b|\xf4\x90\x80\x80|\xf5\x80\x80\x80"),
            "\\xC0\\x9B|\\xC1\\xBF|\\xE0\\x82\\x9B|\\xED\\xA0\\x80|\\xF0\\x80\\x80\\x9B|\\xF4\\x90\\x80\\x80|\\xF5\\x80\\x80\\x80");
  const std::string kept = "\xc2\xa0 \xdf\xbf \xe0\xa0\x80 \xed\x9f\xbf \xee\x80\x80 \xf0\x90\x80\x80 \xf4\x8f\xbf\xbf";
  EXPECT_EQ(lineForTerminal(kept), kept);
}
