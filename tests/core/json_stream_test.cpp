#include "core/json_stream.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace scaffold::core;

namespace {
std::string domError(const std::string& text, std::size_t max_elements = 1000, std::size_t max_values = 100000,
                     JsonLimits lim = {}) {
  json out;
  JsonDomHandler dom(max_elements, max_values);
  try {
    readJson(text, dom.into(out), lim);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

// Collects the numbers of an array of arrays, checking each is a number.
struct Rows final : JsonHandler {
  struct Cell final : JsonHandler {
    std::vector<double>* out;
    const char* expects() const override { return "a number"; }
    void scalar(JsonReader& r, json&& v) override { out->push_back(Node::number(v, -10, 10, [&] { return r.pointer(); })); }
  };
  struct Row final : JsonHandler {
    Cell* cell;
    const char* expects() const override { return "an array"; }
    void beginArray(JsonReader&) override {}
    JsonHandler& element(JsonReader& r, std::size_t i) override {
      if (i >= 2) r.fail("too long");
      return *cell;
    }
  };
  std::vector<double> values;
  Cell cell;
  Row row;
  Rows() { cell.out = &values, row.cell = &cell; }
  const char* expects() const override { return "an array"; }
  void beginArray(JsonReader&) override {}
  JsonHandler& element(JsonReader&, std::size_t) override { return row; }
};
}  // namespace

TEST(JsonStream, DomEqualsNlohmannsParse) {
  const std::string text = R"({"a": [1, -2, 3.5, "x", null, true, {"b": {}}], "c": 18446744073709551615, "d": []})";
  json out;
  JsonDomHandler dom(1000, 1000);
  readJson(text, dom.into(out));
  EXPECT_EQ(out, json::parse(text));
  EXPECT_TRUE(out["c"].is_number_unsigned());
}

TEST(JsonStream, ErrorsCarryTheFullPointer) {
  Rows h;
  EXPECT_NO_THROW(readJson("[[1, 2], [3]]", h));
  EXPECT_EQ(h.values, (std::vector<double>{1, 2, 3}));
  Rows bad;
  try {
    readJson("[[1, 2], [3, \"x\"]]", bad);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "/1/1: expected a number, found string");
  }
  Rows range;
  EXPECT_THROW(readJson("[[1, 11]]", range), LoadError);
  Rows wrong;
  try {
    readJson("[[1, 2, 3]]", wrong);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "/0: too long");  // the container's pointer
  }
  Rows notArray;
  try {
    readJson("[{\"a\": 1}]", notArray);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "/0: expected an array, found object");
  }
}

TEST(JsonStream, DuplicateKeysAreRefusedWithTheirPointer) {
  EXPECT_EQ(domError(R"({"a": {"b": 1, "c": 2, "b": 3}})"),
            "/a/b: duplicate key \"b\" (each key may appear once in an object)");
  // Beyond the first 16 keys the check is hashed: still found.
  std::string many = "{";
  for (int i = 0; i < 40; ++i) many += "\"k" + std::to_string(i) + "\": 0, ";
  EXPECT_EQ(domError(many + "\"k33\": 1}"), "/k33: duplicate key \"k33\" (each key may appear once in an object)");
  EXPECT_EQ(domError(many + "\"k40\": 1}"), "");
}

TEST(JsonStream, LimitsAreCheckedAsValuesArrive) {
  EXPECT_EQ(domError("[1, 2, 3, 4]", 3), "array has more than the limit of 3 elements");
  EXPECT_EQ(domError("{\"x\": [[1, 2], [3]]}", 1000, 4), "/x/0/1: holds more than the limit of 4 values");
  JsonLimits lim;
  lim.max_members = 2;
  EXPECT_EQ(domError(R"({"a": 1, "b": 2, "c": 3})", 1000, 1000, lim), "object has more than the limit of 2 members");
  lim = {};
  lim.max_depth = 3;
  EXPECT_EQ(domError("[[[1]]]", 1000, 1000, lim), "");
  EXPECT_EQ(domError("[[[[1]]]]", 1000, 1000, lim), "/0/0/0: nesting deeper than 3 levels");
  lim = {};
  lim.max_values = 4;  // every value counts, members nobody reads too
  EXPECT_EQ(domError("[1, 2, 3]", 1000, 1000, lim), "");
  EXPECT_EQ(domError("[1, 2, 3, 4]", 1000, 1000, lim), "/3: the file holds more than the limit of 4 JSON values");
}

TEST(JsonStream, SyntaxErrorsGiveLineAndColumnAndAByteOrderMarkIsSkipped) {
  EXPECT_EQ(domError("{\n  \"a\": 1,\n  \"b\" 2}").rfind("line 3, column 7: invalid JSON (unexpected '2'", 0), 0u);
  EXPECT_EQ(domError("\xEF\xBB\xBF{\"a\": 1}"), "");
  EXPECT_NE(domError("[1, 2").find("unexpected end of input"), std::string::npos);
  EXPECT_NE(domError("[1] [2]").find("invalid JSON"), std::string::npos);  // one value only
  EXPECT_NE(domError("[\"\xff\"]").find("invalid JSON"), std::string::npos);  // not UTF-8
  // A NUL byte between tokens is named with its place (nlohmann would call it the end).
  EXPECT_EQ(domError(std::string("[1,\n \0 2]", 9)), "line 2, column 2: invalid JSON (a NUL byte)");
}

TEST(JsonStream, StreamsFromAnIstream) {
  std::istringstream in(R"({"a": [1, 2]})");
  json out;
  JsonDomHandler dom(10, 10);
  readJson(in, dom.into(out));
  EXPECT_EQ(out["a"].size(), 2u);
}

// A million small objects in one array: the callback parse rescanned the parent each time an
// object closed (quadratic, never finished); the SAX reader is linear. Guarded by the test's
// ctest TIMEOUT; the speed itself is in BM_LoadTrack.
TEST(JsonStream, LinearTimeForAMillionEmptyObjects) {
  std::string text = "[";
  for (int i = 0; i < 1'000'000; ++i) text += i ? ",{}" : "{}";
  text += "]";
  json out;
  JsonDomHandler dom(2'000'000, 3'000'000);
  readJson(text, dom.into(out));
  EXPECT_EQ(out.size(), 1'000'000u);
  EXPECT_EQ(domError(text, 10'000), "array has more than the limit of 10000 elements");
}
