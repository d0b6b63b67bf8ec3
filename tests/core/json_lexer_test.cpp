#include "core/json_lexer.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

using namespace scaffold::core;

namespace {

// nlohmann's own DOM builder behind the json_sax interface.
struct DomBuilder final : nlohmann::json_sax<json> {
  explicit DomBuilder(json& out) : dom(out, true) {}
  bool null() override { return dom.null(); }
  bool boolean(bool v) override { return dom.boolean(v); }
  bool number_integer(number_integer_t v) override { return dom.number_integer(v); }
  bool number_unsigned(number_unsigned_t v) override { return dom.number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) override { return dom.number_float(v, s); }
  bool string(string_t& v) override { return dom.string(v); }
  bool binary(binary_t& v) override { return dom.binary(v); }
  bool start_object(std::size_t n) override { return dom.start_object(n); }
  bool key(string_t& k) override { return dom.key(k); }
  bool end_object() override { return dom.end_object(); }
  bool start_array(std::size_t n) override { return dom.start_array(n); }
  bool end_array() override { return dom.end_array(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
  nlohmann::detail::json_sax_dom_parser<json> dom;
};

// Parses with core/json_lexer into nlohmann's own DOM builder: "" and the DOM, or the error.
std::string parseOurs(const std::string& text, json& out, bool streamed = false) {
  out = json();
  DomBuilder dom(out);
  try {
    if (streamed) {
      std::istringstream in(text);
      parseJson(*in.rdbuf(), dom);
    } else {
      parseJson(std::string_view(text), dom);
    }
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

// Concatenation without operator+ on temporaries (GCC 12 warns falsely there, -Wrestrict).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (auto p : parts) s.append(p);
  return s;
}

std::string error(const std::string& text) {
  json out;
  return parseOurs(text, out);
}

// Both parsers accept the text or both refuse it; where they accept, the values are the same,
// with the same types (dump() writes 1, 1.0 and -0.0 differently) and the same doubles.
void expectSameAsNlohmann(const std::string& text) {
  json ours;
  const std::string err = parseOurs(text, ours);
  // nlohmann's one difference (see json_lexer.h): it accepts a value followed by a NUL.
  const bool theirs_ok = json::accept(text) && text.find('\0') == std::string::npos;
  ASSERT_EQ(err.empty(), theirs_ok) << "input: " << testing::PrintToString(text) << "\nours: " << err;
  json streamed;
  const std::string streamed_err = parseOurs(text, streamed, true);
  EXPECT_EQ(streamed_err, err) << "from a stream";
  if (!theirs_ok) {
    EXPECT_NE(err.find(": invalid JSON ("), std::string::npos) << err;
    return;
  }
  const json theirs = json::parse(text);
  EXPECT_EQ(ours, theirs) << testing::PrintToString(text);
  EXPECT_EQ(ours.dump(), theirs.dump()) << testing::PrintToString(text);
  EXPECT_EQ(streamed.dump(), theirs.dump());
}

}  // namespace

TEST(JsonLexer, AcceptsAndRefusesWhatNlohmannDoesOnEdgeCases) {
  const char* cases[] = {
      // numbers
      "0", "-0", "1", "-1", "0.5", "-0.0", "1e5", "1E5", "1e+5", "1e-5", "1.5e300", "2.2250738585072014e-308",
      "4.9e-324", "2.4e-324", "1e-400", "-1e-400", "1e308", "1.7976931348623157e308", "1.7976931348623159e308", "1e400",
      "-1e400", "18446744073709551615", "18446744073709551616", "-9223372036854775808", "-9223372036854775809",
      "0.1000000000000000055511151231257827", "123456789012345678901234567890", "01", "-01", "1.", ".5", "-", "+1", "1e",
      "1e+", "1.e5", "--1", "0x10", "1.5.5", "1e5e5", "NaN", "Infinity", "-Infinity", "[1,2,]", "[,1]", "[1 2]",
      // strings
      R"("")", R"("abc")", R"("\"\\\/\b\f\n\r\t")", R"("\u0041\u00e9\u20AC")", R"("\ud83d\ude00")", R"("\u0000")",
      R"("\ud83d")", R"("\ude00")", R"("\ud83d\u0041")", R"("\ud83dx")", R"("\u12")", R"("\u12g4")", R"("\x")", "\"abc",
      "\"\t\"", "\"\n\"", "\"\x7f\"", "\"\xc3\xa9\"", "\"\xe2\x82\xac\"", "\"\xf0\x9f\x98\x80\"", "\"\xc0\x80\"",
      "\"\xc1\xbf\"", "\"\xe0\x80\x80\"", "\"\xed\xa0\x80\"", "\"\xf4\x90\x80\x80\"", "\"\xf5\x80\x80\x80\"", "\"\xff\"",
      "\"\xc3\"", "\"\xe2\x82\"", "\"\x80\"",
      // literals, containers, whitespace
      "true", "false", "null", "tru", "nul", "True", "nulll", "true false", "[]", "{}", "[[]]", "{\"a\":{}}",
      " \t\r\n[ 1 , { \"a\" : [ true , null ] } ] \n", "{\"a\" 1}", "{\"a\":}", "{1:2}", "{\"a\":1,}", "{\"a\":1 \"b\":2}",
      "{\"a\":1,\"a\":2}", "[1]]", "{}}", "", " ", "\xEF\xBB\xBF[1]", "\xEF\xBB[1]", "[1] [2]", "[1]x", "[\"a\" : 1]",
  };
  for (const char* c : cases) expectSameAsNlohmann(c);
  expectSameAsNlohmann(std::string("[1,\0 2]", 7));
  // The one difference: nlohmann stops reading at a NUL byte, so it accepts what follows a
  // value and a NUL; this parser reads to the end and refuses the NUL.
  EXPECT_TRUE(json::accept(std::string("[1]\0x", 5)));
  EXPECT_EQ(error(std::string("[1]\0x", 5)), "line 1, column 4: invalid JSON (a NUL byte)");
  EXPECT_EQ(error(std::string("{\"a\": 1}\n\0", 10)), "line 2, column 1: invalid JSON (a NUL byte)");
  expectSameAsNlohmann(std::string("\"a\0b\"", 5));
}

TEST(JsonLexer, AgreesWithNlohmannOnMutatedDocuments) {
  const std::string seeds[] = {
      R"({"version": 1, "points": [[0.25, -1.5e-3, 7, 18446744073709551615], [-0, 1E2]], "name": "l\u00e9ft \ud83d\ude00",)"
      R"( "ok": [true, false, null], "nested": {"a": {"b": []}, "c": ""}})",
      "[\"\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80\", -9223372036854775808, 1.7976931348623157e308, 4.9e-324, {\"\": 0}]",
  };
  const std::string alphabet = std::string("{}[]\",:\\ \n\t0123456789eE+-.tfnulrsa/bu\xff\xc3\xa9\xed\xa0\x80\xf4\x8f") +
                               std::string(1, '\0');
  std::mt19937 rng(20261217);
  int accepted = 0;
  for (int round = 0; round < 20000; ++round) {
    std::string t = seeds[round % 2];
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits && !t.empty(); ++e) {
      const std::size_t at = rng() % t.size();
      switch (rng() % 4) {
        case 0: t.erase(at, 1 + rng() % 3); break;
        case 1: t.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        case 2: t[at] = alphabet[rng() % alphabet.size()]; break;
        default: t.resize(at); break;
      }
    }
    expectSameAsNlohmann(t);
    if (::testing::Test::HasFailure()) return;  // one input is enough to read
    accepted += error(t).empty() ? 1 : 0;
  }
  EXPECT_GT(accepted, 1000);  // the mutations also give valid documents, so values are compared too
}

TEST(JsonLexer, TokensAcrossTheStreamBlocksAreReadWhole) {
  // The stream is read in blocks of 64 KiB: shift a document of every kind of token across
  // the first block's end one byte at a time, so that each token is cut at each of its bytes.
  const std::string doc = R"([0, -12.5e-3, 18446744073709551615, "plain text", "\u00e9\ud83d\ude00\n", ")"
                          "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80\", true, false, null, {\"key\": [[]]}]";
  ASSERT_TRUE(json::accept(doc));
  const std::size_t block = std::size_t{1} << 16;
  for (std::size_t cut = 0; cut <= doc.size(); ++cut) {
    const std::string text = cat({std::string(block - cut, ' '), doc});
    expectSameAsNlohmann(text);
    if (::testing::Test::HasFailure()) return;
  }
  // And a long document over many blocks.
  std::string text = "[";
  for (int i = 0; i < 30000; ++i) {
    if (i) text += ",";
    switch (i % 5) {
      case 0: text += cat({std::to_string(i), ".25e-", std::to_string(i % 300)}); break;
      case 1: text += cat({"\"", std::string(static_cast<std::size_t>(i % 17), 'x'), "\\u00e9\xc3\xa9\""}); break;
      case 2: text += i % 2 ? "true" : "false"; break;
      case 3: text += "null"; break;
      default: text += cat({"-", std::to_string(i), "\n"}); break;
    }
  }
  text += "]";
  ASSERT_GT(text.size(), 3 * block);
  expectSameAsNlohmann(text);
}

TEST(JsonLexer, ErrorsNameLineColumnAndProblem) {
  EXPECT_EQ(error("{\n  \"a\": 1,\n  \"b\" 2}"), "line 3, column 7: invalid JSON (unexpected '2'; expected ':' after an object key)");
  EXPECT_EQ(error("[1, 2"), "line 1, column 5: invalid JSON (unexpected end of input; expected ',' or ']' after an array element)");
  EXPECT_EQ(error(std::string("[1,\n \0 2]", 9)), "line 2, column 2: invalid JSON (a NUL byte)");
  EXPECT_EQ(error("[\"a\tb\"]"), "line 1, column 4: invalid JSON (control character U+0009 in a string; write it as \\u0009)");
  EXPECT_EQ(error("[\"\xff\"]"), "line 1, column 3: invalid JSON (byte 0xFF in a string is not UTF-8)");
  EXPECT_EQ(error("[1] [2]"), "line 1, column 5: invalid JSON (unexpected '['; expected the end of the input after the JSON value)");
  EXPECT_EQ(error("[tru]"), "line 1, column 5: invalid JSON (unexpected ']'; expected the literal true)");
  EXPECT_EQ(error("{\"v\": 1e999}"), "line 1, column 7: invalid JSON (number overflow: 1e999 is beyond the range of a double)");
  EXPECT_EQ(error("[\"\\ude00\"]"), "line 1, column 8: invalid JSON (a low surrogate (U+DC00 to U+DFFF) without a high one before it)");
  // An input that ends with a newline ends at that newline, not on a line after it.
  EXPECT_EQ(error("[1,\n"), "line 1, column 4: invalid JSON (unexpected end of input; expected a JSON value)");
  EXPECT_EQ(error("\n\n"), "line 2, column 1: invalid JSON (unexpected end of input; expected a JSON value)");
  EXPECT_EQ(error(""), "line 1, column 1: invalid JSON (unexpected end of input; expected a JSON value)");
  // Lines are counted across the stream's blocks.
  json out;
  const std::string many_lines = cat({"[", std::string(200000, '\n'), "1,]"});
  EXPECT_EQ(parseOurs(many_lines, out, true), "line 200001, column 3: invalid JSON (unexpected ']'; expected a JSON value)");
}

TEST(JsonLexer, ANumberOfTooManyDigitsIsRefusedAtTheLimit) {
  const std::string digits = "0." + std::string(kMaxJsonNumberChars - 2, '7');
  json out;
  EXPECT_EQ(parseOurs(cat({"[", digits, "]"}), out), "");
  EXPECT_EQ(out[0].get<double>(), std::strtod(digits.c_str(), nullptr));
  EXPECT_EQ(error(cat({"[", std::string(kMaxJsonNumberChars + 1, '7'), "]"})),
            "line 1, column 1002: invalid JSON (a number longer than 1000 characters)");
}

TEST(JsonLexer, DeepNestingCostsNoNativeStack) {
  // nlohmann's DOM builder has no depth limit, so this reaches the lexer's own nesting: a
  // recursive parser would overflow the stack long before a million levels.
  const std::size_t depth = 1'000'000;
  json out;
  EXPECT_EQ(parseOurs(cat({std::string(depth, '['), std::string(depth, ']')}), out), "");
  EXPECT_NE(parseOurs(std::string(depth, '['), out).find("unexpected end of input"), std::string::npos);
}
