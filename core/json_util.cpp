#include "core/json_util.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/input_file.h"
#include "core/json_stream.h"

namespace scaffold::core {

std::string escapePointerToken(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

json parseJsonText(std::string_view text, int max_depth, std::size_t max_elements) {
  json out;
  JsonDomHandler dom(max_elements, std::numeric_limits<std::size_t>::max());
  JsonLimits lim;
  lim.max_depth = max_depth;
  lim.max_members = max_elements;
  readJson(text, dom.into(out), lim);
  return out;
}

json parseJsonFile(const std::string& path, std::size_t max_bytes, std::size_t max_elements, std::size_t max_values) {
  InputFile f(path, max_bytes);
  json out;
  JsonDomHandler dom(max_elements, max_values);
  JsonLimits lim;
  lim.max_members = max_elements;
  try {
    readJson(f.stream(), dom.into(out), lim);
  } catch (const LoadError& e) {
    f.checkRead();  // an end of input at the size limit is reported as such
    throw std::runtime_error(path + ": " + e.what());
  }
  f.checkRead();
  return out;
}

// Appends t with control characters (C0, DEL, C1), a byte-order mark and bytes that are not
// well-formed UTF-8 escaped (overlong forms and surrogates too: a lenient terminal decodes an
// overlong C0 9B as CSI), at most max_chars characters ("..." marks the cut); `quoted` also escapes
// '"' and '\\', for text put between quotes.
static void appendEscaped(std::string& out, std::string_view t, std::size_t max_chars, bool quoted) {
  std::size_t chars = 0, i = 0;
  while (i < t.size()) {
    if (chars == max_chars) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(t[i]);
    // Length of a valid UTF-8 sequence starting here (0: not valid).
    // Lead bytes C0, C1 and F5..FF never start one (overlong or beyond U+10FFFF).
    std::size_t len = c < 0x80 ? 1 : (c >= 0xC2 && c <= 0xDF) ? 2 : (c >> 4) == 14 ? 3 : (c >= 0xF0 && c <= 0xF4) ? 4 : 0;
    if (len > 1) {
      if (i + len > t.size()) len = 0;
      for (std::size_t k = 1; k < len; ++k)
        if ((static_cast<unsigned char>(t[i + k]) >> 6) != 2) len = 0;
    }
    if (len > 2) {
      // The second byte's range for the lead bytes that allow overlong forms (E0, F0),
      // surrogates U+D800..U+DFFF (ED) or code points beyond U+10FFFF (F4).
      const auto c1 = static_cast<unsigned char>(t[i + 1]);
      if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) || (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90))
        len = 0;
    }
    char buf[8];
    if (len == 3 && t.substr(i, 3) == "\xEF\xBB\xBF") {  // a byte-order mark: invisible otherwise
      out += "\\uFEFF";
      i += 3;
    } else if (len == 2 && c == 0xC2 && static_cast<unsigned char>(t[i + 1]) < 0xA0) {
      // U+0080..U+009F, the C1 controls: some terminals act on them (CSI is U+009B).
      std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned char>(t[i + 1]));
      out += buf;
      i += 2;
    } else if (len == 0 || c < 0x20 || c == 0x7f) {
      if (c == '\n') out += "\\n";
      else if (c == '\t') out += "\\t";
      else if (c == '\r') out += "\\r";
      else std::snprintf(buf, sizeof buf, "\\x%02X", c), out += buf;
      ++i;
    } else {
      if (quoted && (c == '"' || c == '\\')) out += '\\';
      out.append(t.substr(i, len));
      i += len;
    }
    ++chars;
  }
}

std::string quoteForMessage(std::string_view t, std::size_t max_chars) {
  std::string out = "\"";
  appendEscaped(out, t, max_chars, true);
  return out + "\"";
}

std::string lineForTerminal(std::string_view t) {
  std::string out;
  appendEscaped(out, t, std::string_view::npos, false);
  return out;
}

static const char* typeName(const json& j) { return j.type_name(); }

Node Node::at(const std::string& key) const {
  requireObject();
  auto it = j_->find(key);
  if (it == j_->end()) fail("missing required field \"" + key + "\"");
  return Node(*it, ptr_ + "/" + escapePointerToken(key));
}

Node Node::at(std::size_t i) const { return Node((*j_)[i], ptr_ + "/" + std::to_string(i)); }

std::size_t Node::arraySize(std::size_t max) const {
  if (!j_->is_array()) fail(std::string("expected an array, found ") + typeName(*j_));
  if (j_->size() > max) fail("array has " + std::to_string(j_->size()) + " elements, more than the limit of " +
                             std::to_string(max));
  return j_->size();
}

void Node::requireObject() const {
  if (!j_->is_object()) fail(std::string("expected an object, found ") + typeName(*j_));
}

double Node::number(double lo, double hi) const {
  if (!j_->is_number()) fail(std::string("expected a number, found ") + typeName(*j_));
  const double v = j_->get<double>();
  if (!std::isfinite(v)) fail("number is not finite");
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "value " << v << " is outside [" << lo << ", " << hi << "]";
    fail(os.str());
  }
  return v;
}

long long Node::integer(long long lo, long long hi) const {
  if (!j_->is_number_integer()) fail(std::string("expected an integer, found ") + typeName(*j_));
  long long v = 0;
  if (j_->is_number_unsigned()) {
    const auto u = j_->get<unsigned long long>();
    if (u > static_cast<unsigned long long>(hi))
      fail("value " + std::to_string(u) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    v = static_cast<long long>(u);
  } else {
    v = j_->get<long long>();
  }
  if (v < lo || v > hi)
    fail("value " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

unsigned long long Node::unsignedInteger() const {
  if (!j_->is_number_integer()) fail(std::string("expected an integer, found ") + typeName(*j_));
  if (!j_->is_number_unsigned()) fail("expected a non-negative integer");
  return j_->get<unsigned long long>();
}

std::string Node::string() const {
  if (!j_->is_string()) fail(std::string("expected a string, found ") + typeName(*j_));
  return j_->get<std::string>();
}

std::string labelProblem(std::string_view text) {
  if (text.empty()) return "is empty";
  if (text.size() > kMaxLabelBytes) return "is longer than " + std::to_string(kMaxLabelBytes) + " bytes";
  for (const unsigned char c : text)
    if (c < 0x20 || c == 0x7f || c == '|' || c == '`')
      return "holds " + std::string(c == '|' ? "\"|\"" : c == '`' ? "\"`\"" : "a control character") +
             " (a name is printed in the reports' tables: one line, without | or `)";
  return "";
}

std::string Node::label(bool may_be_empty) const {
  std::string s = string();
  if (s.empty() && may_be_empty) return s;
  if (const std::string problem = labelProblem(s); !problem.empty()) fail(quoteForMessage(s) + " " + problem);
  return s;
}

bool Node::boolean() const {
  if (!j_->is_boolean()) fail(std::string("expected true or false, found ") + typeName(*j_));
  return j_->get<bool>();
}

double Node::numberOr(const std::string& key, double def, double lo, double hi) const {
  return has(key) ? at(key).number(lo, hi) : def;
}
long long Node::integerOr(const std::string& key, long long def, long long lo, long long hi) const {
  return has(key) ? at(key).integer(lo, hi) : def;
}
std::string Node::stringOr(const std::string& key, const std::string& def) const {
  return has(key) ? at(key).string() : def;
}
bool Node::booleanOr(const std::string& key, bool def) const { return has(key) ? at(key).boolean() : def; }

}  // namespace scaffold::core
