#include "core/json_stream.h"

#include "core/json_lexer.h"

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

// core/json_lexer reports syntax errors itself; the json_sax interface still asks for this.
bool JsonReader::parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
  throw JsonSyntaxError("", "byte " + std::to_string(position) + ": invalid JSON (" + ex.what() + ")");
}

// ---- entry points -----------------------------------------------------------------------

void readJson(std::istream& in, JsonHandler& root, const JsonLimits& lim) {
  JsonReader r(root, lim);
  parseJson(*in.rdbuf(), r);
}
void readJson(std::string_view text, JsonHandler& root, const JsonLimits& lim) {
  JsonReader r(root, lim);
  parseJson(text, r);
}

}  // namespace scaffold::core
