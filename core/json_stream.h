// Streaming JSON reading in linear time and bounded memory. core/json_lexer's parser (no
// DOM, no callback re-scans) drives a tree of handlers, one per expected value, which check
// and store what they expect as it arrives. Nesting, object sizes and duplicate keys are
// checked by the reader; each handler checks its own counts, so an oversized or pathological
// file is refused at the first value beyond a limit, before it costs time or memory.
// Every error is a LoadError carrying the JSON pointer of the offending value.
#pragma once
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "core/json_util.h"

namespace scaffold::core {

class JsonReader;

// Receives one JSON value. Each event's default refuses the value with "expected <expects()>,
// found <type>", except member() and element(), which by default skip what they are given.
class JsonHandler {
 public:
  virtual ~JsonHandler() = default;
  virtual const char* expects() const = 0;  // "a number", "an object", ...
  virtual void scalar(JsonReader& r, json&& value);
  virtual void beginObject(JsonReader& r);
  // The handler for the member `key` (the reader has already refused a duplicate key).
  virtual JsonHandler& member(JsonReader& r, const std::string& key);
  virtual void endObject(JsonReader& r) {}
  virtual void beginArray(JsonReader& r);
  // The handler for element `index` (0-based); an array handler refuses one too many here.
  virtual JsonHandler& element(JsonReader& r, std::size_t index);
  virtual void endArray(JsonReader& r, std::size_t count) {}
};

// Accepts any value and keeps nothing: members a reader does not know.
JsonHandler& skipHandler();

// Builds the value it is given as a DOM, refusing a container of more than max_elements
// entries and more than max_values values in all (both checked as they arrive).
class JsonDomHandler : public JsonHandler {
 public:
  JsonDomHandler(std::size_t max_elements, std::size_t max_values) : max_elements_(max_elements), max_values_(max_values) {}
  // The next value goes to *target (reset the count of values).
  JsonDomHandler& into(json& target);
  const char* expects() const override { return "a JSON value"; }
  void scalar(JsonReader& r, json&& value) override;
  void beginObject(JsonReader& r) override;
  JsonHandler& member(JsonReader& r, const std::string& key) override;
  void endObject(JsonReader& r) override { stack_.pop_back(); }
  void beginArray(JsonReader& r) override;
  JsonHandler& element(JsonReader& r, std::size_t index) override;
  void endArray(JsonReader& r, std::size_t) override { stack_.pop_back(); }

 private:
  json& next(JsonReader& r);
  std::size_t max_elements_, max_values_, values_ = 0;
  json* slot_ = nullptr;
  std::vector<json*> stack_;
};

struct JsonLimits {
  int max_depth = 64;
  std::size_t max_members = 10'000;  // per object
  std::size_t max_values = std::numeric_limits<std::size_t>::max();  // in the whole input, skipped ones too
};

// The SAX receiver: keeps the path to the current value (for messages), the nesting depth,
// and each open object's keys, and hands every event to the handler of its value.
class JsonReader final : public nlohmann::json_sax<json> {
 public:
  JsonReader(JsonHandler& root, const JsonLimits& lim) : root_(&root), lim_(lim) {}
  // The JSON pointer of the value being read (of the container in member/element/end calls).
  std::string pointer() const;
  [[noreturn]] void fail(const std::string& problem) const;

  bool null() override { return onScalar(json(nullptr)); }
  bool boolean(bool v) override { return onScalar(json(v)); }
  bool number_integer(number_integer_t v) override { return onScalar(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return onScalar(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return onScalar(json(v)); }
  bool string(string_t& v) override { return onScalar(json(std::move(v))); }
  bool binary(binary_t&) override { return onScalar(json(nullptr)); }
  bool start_object(std::size_t) override;
  bool key(string_t& k) override;
  bool end_object() override;
  bool start_array(std::size_t) override;
  bool end_array() override;
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception& ex) override;

 private:
  struct Frame {
    Frame(JsonHandler* h, bool is_array) : handler(h), array(is_array) {}
    JsonHandler* handler;
    bool array;
    bool in_value = false;   // the pointer includes this frame's current key or index
    std::size_t count = 0;   // elements or members so far
    std::string key;         // current member
    JsonHandler* pending = nullptr;  // handler of the current member's value
    std::vector<std::string> keys;   // seen so far (duplicates are refused): the first 16 here,
    std::unordered_set<std::string> more_keys;  // the rest hashed, so each check is O(1)
  };
  JsonHandler& target();  // the handler of the value that starts now
  void leaveValue();
  bool onScalar(json&& v);

  void count();  // one more value: refused beyond max_values
  JsonHandler* root_;
  JsonLimits lim_;
  std::size_t values_ = 0;
  std::vector<Frame> frames_;
  bool root_done_ = false;
};

// Parses all of the input through `root`. Syntax errors are LoadError("", "line L, column
// C: invalid JSON (...)"); a UTF-8 byte-order mark at the start is skipped.
void readJson(std::istream& in, JsonHandler& root, const JsonLimits& lim = {});
void readJson(std::string_view text, JsonHandler& root, const JsonLimits& lim = {});

}  // namespace scaffold::core
