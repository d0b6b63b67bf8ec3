#include "core/json_lexer.h"

#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <locale.h>
#include <string>
#include <vector>

namespace scaffold::core {

namespace {

constexpr std::size_t kBlock = std::size_t{1} << 16;

bool isDigit(int c) { return c >= '0' && c <= '9'; }

std::string hexByte(int c) {
  static const char* digits = "0123456789ABCDEF";
  return std::string("0x") + digits[(c >> 4) & 15] + digits[c & 15];
}

// A byte as a message shows it: a printable ASCII character quoted, anything else in hex.
std::string describe(int c) {
  if (c >= 0x20 && c < 0x7F) return std::string("'") + static_cast<char>(c) + "'";
  return "byte " + hexByte(c);
}

// strtod in the "C" locale, whatever locale the program runs in (Qt sets the user's).
// (Should the "C" locale object not be made, plain strtod: right unless the locale's decimal
// point is not '.'.)
double strtodC(const char* s) {
  static const locale_t c_locale = newlocale(LC_ALL_MASK, "C", locale_t{});
  return c_locale ? strtod_l(s, nullptr, c_locale) : std::strtod(s, nullptr);
}

class Parser {
 public:
  Parser(std::streambuf* sb, std::string_view text, nlohmann::json_sax<json>& sax) : sb_(sb), sax_(sax) {
    if (sb_) {
      buf_.resize(kBlock);
      p_ = e_ = start_ = buf_.data();
    } else {
      p_ = start_ = text.data();
      e_ = p_ + text.size();
    }
  }

  void run() {
    skipByteOrderMark();
    for (;;) {
      if (value()) continue;  // a container opened: its first value follows
      if (!nextValueExpected()) return;
    }
  }

 private:
  // ---- input --------------------------------------------------------------------------
  bool refill() {
    if (!sb_) return false;
    base_ += static_cast<std::size_t>(e_ - start_);
    const std::streamsize got = sb_->sgetn(buf_.data(), static_cast<std::streamsize>(kBlock));
    p_ = start_ = buf_.data();
    e_ = p_ + (got > 0 ? got : 0);
    return got > 0;
  }
  int peek() { return p_ < e_ || refill() ? static_cast<unsigned char>(*p_) : -1; }
  std::size_t offset() const { return base_ + static_cast<std::size_t>(p_ - start_); }

  // ---- errors -------------------------------------------------------------------------
  [[noreturn]] static void failAt(std::size_t line, std::size_t column, const std::string& problem) {
    throw JsonSyntaxError("", "line " + std::to_string(line) + ", column " + std::to_string(column) +
                                  ": invalid JSON (" + problem + ")");
  }
  // At the byte at offset `at` on the current line.
  [[noreturn]] void failAtOffset(std::size_t at, const std::string& problem) const {
    failAt(line_, at - line_start_ + 1, problem);
  }
  // At the byte peek() returned (or the end of the input when it returned -1).
  [[noreturn]] void fail(int c, const std::string& expected) const {
    if (c < 0) {  // at the last byte, which may be the newline that ended the line before
      const std::size_t end = offset();
      const std::string problem = "unexpected end of input; expected " + expected;
      if (end > line_start_) failAtOffset(end - 1, problem);
      if (line_ > 1) failAt(line_ - 1, line_start_ - previous_line_start_, problem);
      failAt(1, 1, problem);  // an empty input
    }
    if (c == 0) failAtOffset(offset(), "a NUL byte");
    failAtOffset(offset(), "unexpected " + describe(c) + "; expected " + expected);
  }

  // ---- grammar ------------------------------------------------------------------------
  void skipByteOrderMark() {
    static const unsigned char bom[3] = {0xEF, 0xBB, 0xBF};
    if (peek() != bom[0]) return;
    for (unsigned char b : bom) {
      const int c = peek();
      if (c != b) fail(c, "a JSON value (the input starts like a UTF-8 byte-order mark)");
      ++p_;
    }
  }

  void skipSpace() {
    for (;;) {
      while (p_ < e_) {
        const char c = *p_;
        if (c == ' ' || c == '\t' || c == '\r') {
          ++p_;
        } else if (c == '\n') {
          ++p_;
          ++line_;
          previous_line_start_ = line_start_;
          line_start_ = offset();
        } else {
          return;
        }
      }
      if (!refill()) return;
    }
  }

  // One value, or a container's opening only: true when its first value follows (the loop in
  // run() reads it, so nesting costs no native stack).
  bool value() {
    skipSpace();
    const int c = peek();
    switch (c) {
      case '{':
        ++p_;
        sax_.start_object(static_cast<std::size_t>(-1));
        skipSpace();
        if (peek() == '}') {
          ++p_;
          sax_.end_object();
          return false;
        }
        stack_.push_back('{');
        key();
        return true;
      case '[':
        ++p_;
        sax_.start_array(static_cast<std::size_t>(-1));
        skipSpace();
        if (peek() == ']') {
          ++p_;
          sax_.end_array();
          return false;
        }
        stack_.push_back('[');
        return true;
      case '"':
        string(str_);
        sax_.string(str_);
        return false;
      case 't':
        literal("true");
        sax_.boolean(true);
        return false;
      case 'f':
        literal("false");
        sax_.boolean(false);
        return false;
      case 'n':
        literal("null");
        sax_.null();
        return false;
      default:
        if (c == '-' || isDigit(c)) return number(), false;
        fail(c, "a JSON value");
    }
  }

  // After a value: closes the containers that end here; true when another value follows
  // (an element, or a member whose key has been read), false at the end of the input.
  bool nextValueExpected() {
    for (;;) {
      skipSpace();
      const int c = peek();
      if (stack_.empty()) {
        if (c >= 0) fail(c, "the end of the input after the JSON value");
        return false;
      }
      if (stack_.back() == '[') {
        if (c == ',') return ++p_, true;
        if (c != ']') fail(c, "',' or ']' after an array element");
        ++p_;
        stack_.pop_back();
        sax_.end_array();
      } else {
        if (c == ',') {
          ++p_;
          key();
          return true;
        }
        if (c != '}') fail(c, "',' or '}' after an object member");
        ++p_;
        stack_.pop_back();
        sax_.end_object();
      }
    }
  }

  void key() {
    skipSpace();
    const int c = peek();
    if (c != '"') fail(c, "a string key");
    string(str_);
    sax_.key(str_);
    skipSpace();
    const int colon = peek();
    if (colon != ':') fail(colon, "':' after an object key");
    ++p_;
  }

  void literal(const char* word) {
    for (const char* w = word; *w; ++w) {
      const int c = peek();
      if (c != static_cast<unsigned char>(*w)) fail(c, std::string("the literal ") + word);
      ++p_;
    }
  }

  void string(std::string& out) {
    out.clear();
    ++p_;  // the opening quote
    for (;;) {
      const char* q = p_;
      while (q < e_) {
        const auto c = static_cast<unsigned char>(*q);
        if (c == '"' || c == '\\' || c < 0x20 || c >= 0x80) break;
        ++q;
      }
      out.append(p_, q);
      p_ = q;
      const int c = peek();
      if (c == '"') return static_cast<void>(++p_);
      if (c == '\\') {
        escape(out);
      } else if (c >= 0x80) {
        utf8(out);
      } else if (c < 0) {
        fail(c, "'\"' to close the string");
      } else if (c < 0x20) {
        failAtOffset(offset(), "control character U+00" + hexByte(c).substr(2) +
                                   " in a string; write it as \\u00" + hexByte(c).substr(2));
      }  // else the next block starts with ordinary characters: scan on
    }
  }

  unsigned hex4() {
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      const int c = peek();
      int d = -1;
      if (isDigit(c)) d = c - '0';
      else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
      if (d < 0) fail(c, "four hexadecimal digits after \\u");
      v = v * 16 + static_cast<unsigned>(d);
      ++p_;
    }
    return v;
  }

  void escape(std::string& out) {
    ++p_;  // the backslash
    const int c = peek();
    switch (c) {
      case '"': out += '"'; break;
      case '\\': out += '\\'; break;
      case '/': out += '/'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'u': {
        ++p_;
        unsigned cp = hex4();
        if (cp >= 0xDC00 && cp <= 0xDFFF) failAtOffset(offset() - 1, "a low surrogate (U+DC00 to U+DFFF) without a high one before it");
        if (cp >= 0xD800 && cp <= 0xDBFF) {
          const int b = peek();
          if (b != '\\') fail(b, "\\u and a low surrogate (U+DC00 to U+DFFF) after a high surrogate");
          ++p_;
          const int u = peek();
          if (u != 'u') fail(u, "\\u and a low surrogate (U+DC00 to U+DFFF) after a high surrogate");
          ++p_;
          const unsigned lo = hex4();
          if (lo < 0xDC00 || lo > 0xDFFF) failAtOffset(offset() - 1, "a high surrogate followed by something other than a low surrogate");
          cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
        }
        appendUtf8(out, cp);
        return;
      }
      default: fail(c, "an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\u)");
    }
    ++p_;
  }

  static void appendUtf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  // One UTF-8 encoded character of 2 to 4 bytes (RFC 3629: no overlong forms, no surrogates,
  // nothing above U+10FFFF).
  void utf8(std::string& out) {
    const int lead = peek();
    int more = 0, lo = 0x80, hi = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) more = 1;
    else if (lead == 0xE0) more = 2, lo = 0xA0;
    else if ((lead >= 0xE1 && lead <= 0xEC) || lead == 0xEE || lead == 0xEF) more = 2;
    else if (lead == 0xED) more = 2, hi = 0x9F;
    else if (lead == 0xF0) more = 3, lo = 0x90;
    else if (lead >= 0xF1 && lead <= 0xF3) more = 3;
    else if (lead == 0xF4) more = 3, hi = 0x8F;
    else failAtOffset(offset(), "byte " + hexByte(lead) + " in a string is not UTF-8");
    out += static_cast<char>(lead);
    ++p_;
    for (int i = 0; i < more; ++i, lo = 0x80, hi = 0xBF) {
      const int c = peek();
      if (c < lo || c > hi) {
        if (c < 0) fail(c, "the rest of a UTF-8 character");
        failAtOffset(offset(), "byte " + hexByte(c) + " in a string is not UTF-8");
      }
      out += static_cast<char>(c);
      ++p_;
    }
  }

  void number() {
    std::size_t n = 0;
    const std::size_t begin = offset();
    int c = peek();
    const auto take = [&] {
      if (n == kMaxJsonNumberChars)
        failAtOffset(offset(), "a number longer than " + std::to_string(kMaxJsonNumberChars) + " characters");
      num_[n++] = static_cast<char>(c);
      ++p_;
      c = peek();
    };
    const auto digits = [&](const char* what) {
      if (!isDigit(c)) fail(c, what);
      while (isDigit(c)) take();
    };
    const bool negative = c == '-';
    if (negative) take();
    if (c == '0') take();
    else digits("a digit");
    bool integer = true;
    if (c == '.') {
      take();
      digits("a digit after the decimal point");
      integer = false;
    }
    if (c == 'e' || c == 'E') {
      take();
      if (c == '+' || c == '-') take();
      digits("a digit in the exponent");
      integer = false;
    }
    num_[n] = '\0';
    const char* end = num_ + n;
    if (integer) {  // as nlohmann: an integer that fits is kept exact, one that does not is a double
      if (negative) {
        std::int64_t v = 0;
        const auto r = std::from_chars(num_, end, v);
        if (r.ec == std::errc() && r.ptr == end) return static_cast<void>(sax_.number_integer(v));
      } else {
        std::uint64_t v = 0;
        const auto r = std::from_chars(num_, end, v);
        if (r.ec == std::errc() && r.ptr == end) return static_cast<void>(sax_.number_unsigned(v));
      }
    }
    double v = 0;
    const auto r = std::from_chars(num_, end, v);
    // Out of range: from_chars leaves v as it was; strtod gives the zero of an underflow and
    // the infinity of an overflow.
    if (r.ec == std::errc::result_out_of_range) v = strtodC(num_);
    if (!std::isfinite(v)) failAtOffset(begin, "number overflow: " + std::string(num_, std::min<std::size_t>(n, 40)) + (n > 40 ? "..." : "") + " is beyond the range of a double");
    sax_.number_float(v, token_);
  }

  std::streambuf* sb_;
  nlohmann::json_sax<json>& sax_;
  std::vector<char> buf_;
  const char* p_ = nullptr;      // next byte
  const char* e_ = nullptr;      // end of the bytes at hand
  const char* start_ = nullptr;  // the byte at offset base_
  std::size_t base_ = 0;
  std::size_t line_ = 1, line_start_ = 0;  // line number and offset of its first byte
  std::size_t previous_line_start_ = 0;
  std::vector<char> stack_;                // '[' or '{' for each open container
  std::string str_;
  std::string token_;  // number_float's token string: receivers here do not read it
  char num_[kMaxJsonNumberChars + 1] = {};
};

}  // namespace

void parseJson(std::streambuf& in, nlohmann::json_sax<json>& sax) { Parser(&in, {}, sax).run(); }
void parseJson(std::string_view text, nlohmann::json_sax<json>& sax) { Parser(nullptr, text, sax).run(); }

}  // namespace scaffold::core
