// Checked reading of untrusted JSON: every error names the JSON place (a JSON pointer) and
// the problem; the caller prefixes the file name.
#pragma once
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace scaffold::core {

using nlohmann::json;

// "FILE: /json/pointer: problem" once the file is known.
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string pointer, std::string problem)
      : std::runtime_error((pointer.empty() ? std::string("/") : pointer) + ": " + problem),
        pointer_(std::move(pointer)),
        problem_(std::move(problem)) {}
  const std::string& pointer() const { return pointer_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string pointer_, problem_;
};

// Parses text, refusing nesting deeper than max_depth. Syntax errors become
// LoadError("", "line L, column C: ...").
json parseJsonText(const std::string& text, int max_depth = 64);
// Reads a whole file of at most max_bytes; errors (missing, too large) as std::runtime_error.
std::string readFileText(const std::string& path, std::size_t max_bytes = std::size_t(1) << 30);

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
  long long integer(long long lo, long long hi) const;
  unsigned long long unsignedInteger() const;  // any value of 0..2^64-1
  std::string string() const;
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
