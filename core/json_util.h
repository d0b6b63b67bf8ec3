// Checked reading of untrusted JSON: every error names the JSON place (a JSON pointer) and
// the problem; the caller prefixes the file name.
#pragma once
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace scaffold::core {

using nlohmann::json;

// "FILE: /json/pointer: problem" once the file is known.
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string pointer, std::string problem)
      // A problem of the whole document (empty pointer) reads "FILE: problem", not "FILE: /: ...".
      : std::runtime_error(pointer.empty() ? problem : pointer + ": " + problem),
        pointer_(std::move(pointer)),
        problem_(std::move(problem)) {}

 protected:
  struct WithoutPointer {};
  LoadError(WithoutPointer, std::string problem) : std::runtime_error(problem), problem_(std::move(problem)) {}

 public:
  const std::string& pointer() const { return pointer_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string pointer_, problem_;
};

// A text that is not JSON at all, as opposed to JSON of the wrong shape. Its place is a line
// and column (or byte), so its message has no JSON pointer: "line 3, column 7: invalid JSON (...)".
class JsonSyntaxError : public LoadError {
 public:
  JsonSyntaxError(const std::string& pointer, std::string problem)
      : LoadError(WithoutPointer{}, pointer.empty() ? std::move(problem) : pointer + ": " + problem) {}
};

// Parses text in linear time (core/json_stream.h), refusing nesting deeper than max_depth,
// duplicate keys and containers of more than max_elements entries. Syntax errors become
// JsonSyntaxError("", "line L, column C: invalid JSON (...)").
json parseJsonText(std::string_view text, int max_depth = 64, std::size_t max_elements = 10'000'000);
// Parses a regular file of at most max_bytes the same way (core/input_file.h refuses FIFOs,
// devices and folders). File errors are InputError, JSON errors "PATH: /pointer: problem".
json parseJsonFile(const std::string& path, std::size_t max_bytes, std::size_t max_elements, std::size_t max_values);

// User text quoted for a message: control characters and bytes that are not UTF-8 escaped
// (a NUL would cut the message), at most max_chars characters kept ("..." marks the cut).
std::string quoteForMessage(std::string_view text, std::size_t max_chars = 60);
// A message as one line for a terminal, escaped as quoteForMessage does but not quoted or cut:
// a file name with a line break or an escape sequence cannot forge lines or colours.
std::string lineForTerminal(std::string_view text);

// A name the reports print in Markdown tables and headings (a track's, a policy's, a method's):
// "" when it is one line of at most kMaxLabelBytes bytes without | or `, else what is wrong.
constexpr std::size_t kMaxLabelBytes = 200;
std::string labelProblem(std::string_view text);

// A JSON value with the pointer it was found at.
class Node {
 public:
  Node(const json& j, std::string ptr) : j_(&j), ptr_(std::move(ptr)) {}
  const json& raw() const { return *j_; }
  const std::string& pointer() const { return ptr_; }
  [[noreturn]] void fail(const std::string& problem) const { throw LoadError(ptr_, problem); }

  Node at(const std::string& key) const;  // required member of an object
  bool has(const std::string& key) const { return j_->is_object() && j_->contains(key); }
  Node at(std::size_t i) const;           // element of an array
  std::size_t arraySize(std::size_t max = 10'000'000) const;
  void requireObject() const;
  double number(double lo = -1e300, double hi = 1e300) const;  // finite, in [lo, hi]
  // The same checks without a Node: the value, or a LoadError at `pointer` (built only then).
  template <class PointerFn>
  static double number(const json& j, double lo, double hi, PointerFn&& pointer) {
    if (j.is_number()) {
      const double v = j.get<double>();
      if (v >= lo && v <= hi) return v;  // NaN fails both comparisons
    }
    return Node(j, pointer()).number(lo, hi);  // throws with the message
  }
  template <class PointerFn>
  static long long integer(const json& j, long long lo, long long hi, PointerFn&& pointer) {
    if (j.is_number_unsigned()) {  // nlohmann reads every non-negative integer as unsigned
      const auto u = j.get<unsigned long long>();
      if (hi >= 0 && u <= static_cast<unsigned long long>(hi) && static_cast<long long>(u) >= lo)
        return static_cast<long long>(u);
    } else if (j.is_number_integer()) {
      const long long v = j.get<long long>();
      if (v >= lo && v <= hi) return v;
    }
    return Node(j, pointer()).integer(lo, hi);  // checks again, and throws when it fails
  }
  long long integer(long long lo, long long hi) const;
  unsigned long long unsignedInteger() const;  // any value of 0..2^64-1
  std::string string() const;
  std::string label(bool may_be_empty = false) const;  // a string that passes labelProblem
  bool boolean() const;

  double numberOr(const std::string& key, double def, double lo = -1e300, double hi = 1e300) const;
  long long integerOr(const std::string& key, long long def, long long lo, long long hi) const;
  std::string stringOr(const std::string& key, const std::string& def) const;
  bool booleanOr(const std::string& key, bool def) const;

 private:
  const json* j_;
  std::string ptr_;
};

std::string escapePointerToken(const std::string& key);

}  // namespace scaffold::core
