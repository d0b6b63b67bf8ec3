#include "core/json_stream.h"

namespace scaffold::core {

// ---- handlers ---------------------------------------------------------------------------

void JsonHandler::scalar(JsonReader& r, json&& v) { r.fail(std::string("expected ") + expects() + ", found " + v.type_name()); }
void JsonHandler::beginObject(JsonReader& r) { r.fail(std::string("expected ") + expects() + ", found object"); }
void JsonHandler::beginArray(JsonReader& r) { r.fail(std::string("expected ") + expects() + ", found array"); }
JsonHandler& JsonHandler::member(JsonReader&, const std::string&) { return skipHandler(); }
JsonHandler& JsonHandler::element(JsonReader&, std::size_t) { return skipHandler(); }

namespace {
class SkipHandler final : public JsonHandler {
 public:
  const char* expects() const override { return "any value"; }
  void scalar(JsonReader&, json&&) override {}
  void beginObject(JsonReader&) override {}
  JsonHandler& member(JsonReader&, const std::string&) override { return *this; }
  void beginArray(JsonReader&) override {}
  JsonHandler& element(JsonReader&, std::size_t) override { return *this; }
};
}  // namespace

JsonHandler& skipHandler() {
  static SkipHandler h;  // stateless
  return h;
}

JsonDomHandler& JsonDomHandler::into(json& target) {
  slot_ = &target;
  values_ = 0;
  stack_.clear();
  return *this;
}

json& JsonDomHandler::next(JsonReader& r) {
  if (++values_ > max_values_) r.fail("holds more than the limit of " + std::to_string(max_values_) + " values");
  return *slot_;
}

void JsonDomHandler::scalar(JsonReader& r, json&& v) { next(r) = std::move(v); }

void JsonDomHandler::beginObject(JsonReader& r) {
  json& j = next(r);
  j = json::object();
  stack_.push_back(&j);
}

JsonHandler& JsonDomHandler::member(JsonReader& r, const std::string& key) {
  json& o = *stack_.back();
  if (o.size() >= max_elements_) r.fail("object has more than the limit of " + std::to_string(max_elements_) + " members");
  slot_ = &o[key];  // map nodes stay put while later members are added
  return *this;
}

void JsonDomHandler::beginArray(JsonReader& r) {
  json& j = next(r);
  j = json::array();
  stack_.push_back(&j);
}

JsonHandler& JsonDomHandler::element(JsonReader& r, std::size_t index) {
  if (index >= max_elements_) r.fail("array has more than the limit of " + std::to_string(max_elements_) + " elements");
  json& a = *stack_.back();
  a.push_back(nullptr);
  slot_ = &a.back();  // valid until the next push_back, by which time this element is complete
  return *this;
}

// ---- reader -----------------------------------------------------------------------------

std::string JsonReader::pointer() const {
  std::string p;
  for (const Frame& f : frames_) {
    if (!f.in_value) break;
    p += '/';
    p += f.array ? std::to_string(f.count - 1) : escapePointerToken(f.key);
  }
  return p;
}

void JsonReader::fail(const std::string& problem) const { throw LoadError(pointer(), problem); }

void JsonReader::count() {
  if (++values_ > lim_.max_values)
    fail("the file holds more than the limit of " + std::to_string(lim_.max_values) + " JSON values");
}

JsonHandler& JsonReader::target() {
  if (frames_.empty()) {
    if (root_done_) fail("more than one JSON value");
    root_done_ = true;
    count();
    return *root_;
  }
  Frame& f = frames_.back();
  JsonHandler* h = f.pending;
  if (f.array) {
    h = &f.handler->element(*this, f.count);
    ++f.count;
  }
  f.in_value = true;
  count();  // at the value's own pointer
  return *h;
}

void JsonReader::leaveValue() {
  if (!frames_.empty()) frames_.back().in_value = false;
}

bool JsonReader::onScalar(json&& v) {
  target().scalar(*this, std::move(v));
  leaveValue();
  return true;
}

bool JsonReader::start_object(std::size_t) {
  JsonHandler& h = target();
  if (static_cast<int>(frames_.size()) >= lim_.max_depth)
    fail("nesting deeper than " + std::to_string(lim_.max_depth) + " levels");
  h.beginObject(*this);
  frames_.emplace_back(&h, false);
  return true;
}

bool JsonReader::key(string_t& k) {
  Frame& f = frames_.back();
  if (++f.count > lim_.max_members)
    fail("object has more than the limit of " + std::to_string(lim_.max_members) + " members");
  bool dup = false;
  if (f.keys.size() < 16) {
    for (const auto& s : f.keys) dup = dup || s == k;
    if (!dup) f.keys.push_back(k);
  } else {
    for (const auto& s : f.keys) dup = dup || s == k;
    dup = dup || !f.more_keys.insert(k).second;
  }
  f.key = std::move(k);
  if (dup) {
    f.in_value = true;
    fail("duplicate key " + quoteForMessage(f.key) + " (each key may appear once in an object)");
  }
  f.pending = &f.handler->member(*this, f.key);
  return true;
}

bool JsonReader::end_object() {
  frames_.back().in_value = false;
  frames_.back().handler->endObject(*this);
  frames_.pop_back();
  leaveValue();
  return true;
}

bool JsonReader::start_array(std::size_t) {
  JsonHandler& h = target();
  if (static_cast<int>(frames_.size()) >= lim_.max_depth)
    fail("nesting deeper than " + std::to_string(lim_.max_depth) + " levels");
  h.beginArray(*this);
  frames_.emplace_back(&h, true);
  return true;
}

bool JsonReader::end_array() {
  Frame& f = frames_.back();
  f.in_value = false;
  f.handler->endArray(*this, f.count);
  frames_.pop_back();
  leaveValue();
  return true;
}

bool JsonReader::parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
  // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C:
  // syntax error while parsing value - ...". Keep "line L, column C" and the problem.
  std::string what = ex.what();
  const auto b = what.find("] ");
  if (b != std::string::npos) what = what.substr(b + 2);
  std::string where = "byte " + std::to_string(position);
  const auto at = what.find(" at line ");
  if (at != std::string::npos) {
    const auto colon = what.find(": ", at);
    if (colon != std::string::npos) {
      where = what.substr(at + 4, colon - at - 4);
      what = what.substr(colon + 2);
    }
  }
  throw JsonSyntaxError("", where + ": invalid JSON (" + what + ")");
}

// ---- entry points -----------------------------------------------------------------------

namespace {

constexpr std::size_t kMaxNumberChars = 1000;

// The characters of the input for nlohmann's iterator adapter, checked on the way: a number
// of more than kMaxNumberChars characters ends the input (and is reported as such). glibc's
// strtod, which the parser calls, takes time quadratic in the digits: a number of a million
// digits took minutes. JSON needs no more than 17 significant digits for a double.
class CheckedChars {
 public:
  explicit CheckedChars(std::streambuf* sb) : sb_(sb) { advance(); }
  int current() const { return cur_; }
  void advance() {
    cur_ = sb_->sbumpc();
    if (cur_ == std::char_traits<char>::eof()) return;
    const char c = static_cast<char>(cur_);
    if (c == '\n') ++line_, col_ = 0;
    else ++col_;
    // nlohmann's lexer takes a NUL byte for the end of the input: remember where it was, so
    // that the error names it instead of "unexpected end of input".
    if (c == '\0' && !in_string_ && !nul_) nul_ = true, nul_line_ = line_, nul_col_ = col_;
    if (in_string_) {
      if (escape_) escape_ = false;
      else if (c == '\\') escape_ = true;
      else if (c == '"') in_string_ = false;
    } else if (c == '"') {
      in_string_ = true, run_ = 0;
    } else if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E') {
      if (++run_ > kMaxNumberChars) too_long_ = true, cur_ = std::char_traits<char>::eof();
    } else {
      run_ = 0;
    }
  }
  void throwIfNul() const {
    if (nul_)
      throw JsonSyntaxError("", "line " + std::to_string(nul_line_) + ", column " + std::to_string(nul_col_) +
                                    ": invalid JSON (a NUL byte)");
  }
  void throwIfTooLong() const {
    if (too_long_)
      throw JsonSyntaxError("", "line " + std::to_string(line_) + ", column " + std::to_string(col_) +
                                    ": invalid JSON (a number longer than " + std::to_string(kMaxNumberChars) +
                                    " characters)");
  }

 private:
  std::streambuf* sb_;
  int cur_ = 0;
  std::size_t run_ = 0, line_ = 1, col_ = 0;
  std::size_t nul_line_ = 0, nul_col_ = 0;
  bool in_string_ = false, escape_ = false, too_long_ = false, nul_ = false;
};

struct CheckedIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;
  CheckedChars* src = nullptr;  // null: the end
  char operator*() const { return static_cast<char>(src->current()); }
  CheckedIterator& operator++() {
    src->advance();
    return *this;
  }
  CheckedIterator operator++(int) {
    CheckedIterator old = *this;
    src->advance();
    return old;
  }
  bool atEnd() const { return !src || src->current() == std::char_traits<char>::eof(); }
  bool operator==(const CheckedIterator& o) const { return atEnd() == o.atEnd(); }
  bool operator!=(const CheckedIterator& o) const { return !(*this == o); }
};

// A read-only stream buffer over text in memory (no copy).
struct MemoryBuf : std::streambuf {
  explicit MemoryBuf(std::string_view t) {
    char* p = const_cast<char*>(t.data());  // only read
    setg(p, p, p + t.size());
  }
};

void run(std::streambuf* sb, JsonHandler& root, const JsonLimits& lim) {
  JsonReader r(root, lim);
  CheckedChars chars(sb);
  try {
    json::sax_parse(CheckedIterator{&chars}, CheckedIterator{}, &r);
  } catch (const JsonSyntaxError&) {
    chars.throwIfTooLong();
    chars.throwIfNul();
    throw;
  } catch (const LoadError&) {
    throw;
  } catch (const json::exception& e) {
    chars.throwIfTooLong();
    chars.throwIfNul();
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    throw JsonSyntaxError("", "invalid JSON (" + what + ")");
  }
}
}  // namespace

void readJson(std::istream& in, JsonHandler& root, const JsonLimits& lim) { run(in.rdbuf(), root, lim); }
void readJson(std::string_view text, JsonHandler& root, const JsonLimits& lim) {
  MemoryBuf buf(text);
  run(&buf, root, lim);
}

}  // namespace scaffold::core
