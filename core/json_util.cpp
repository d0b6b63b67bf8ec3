#include "core/json_util.h"

#include <cmath>
#include <fstream>
#include <sstream>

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

json parseJsonText(const std::string& text, int max_depth) {
  try {
    return json::parse(text, [max_depth](int depth, json::parse_event_t, json&) {
      if (depth > max_depth) throw LoadError("", "nesting deeper than " + std::to_string(max_depth) + " levels");
      return true;
    });
  } catch (const json::parse_error& e) {
    // Byte offset to line and column (1-based).
    std::size_t line = 1, col = 1;
    const std::size_t end = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw LoadError("", "line " + std::to_string(line) + ", column " + std::to_string(col) + ": invalid JSON (" +
                            what + ")");
  } catch (const json::exception& e) {
    // e.g. out_of_range 406: a number too large for a double (found by fuzzing).
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    throw LoadError("", "invalid JSON (" + what + ")");
  }
}

std::string readFileText(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw std::runtime_error(path + ": cannot read file");
  if (static_cast<std::size_t>(size) > max_bytes)
    throw std::runtime_error(path + ": file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
  in.seekg(0);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), size);
  if (!in) throw std::runtime_error(path + ": cannot read file");
  return text;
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
    if (u > static_cast<unsigned long long>(hi)) fail("integer " + std::to_string(u) + " is too large");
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
