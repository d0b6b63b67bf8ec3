// A strict RFC 8259 JSON parser that reports each value to a SAX receiver (nlohmann's
// json_sax interface, so core/json_stream's JsonReader receives the same events as from
// nlohmann's own SAX parser) and keeps nothing but the current token.
//
// Why not nlohmann's sax_parse: its lexer reads one character per call through an input
// adapter and converts numbers with strtod, and a 34 MB session, nine tenths numbers, took
// 0.35-0.5 s to parse. This one scans a buffer of the input directly and converts numbers with
// std::from_chars (correctly rounded, so the doubles are the same as strtod's). What it accepts
// and the values it gives are nlohmann's (tests/core/json_lexer_test.cpp compares the two on
// edge cases and on mutated documents), with one exception: a NUL byte after the value is
// refused, where nlohmann takes it for the end of the input and ignores what follows. The
// wording of its syntax errors is its own.
//
// Errors: JsonSyntaxError("", "line L, column C: invalid JSON (problem)"), L and C 1-based,
// C counted in bytes, at the byte where the problem was found (at the last byte for an
// unexpected end). Errors the receiver throws pass through unchanged.
#pragma once
#include <streambuf>
#include <string_view>

#include "core/json_util.h"

namespace scaffold::core {

// A number token longer than this is refused: JSON needs at most 17 significant digits for a
// double, and a number of a million digits would otherwise cost time for nothing.
constexpr std::size_t kMaxJsonNumberChars = 1000;

// Parses exactly one JSON value (surrounded by whitespace, optionally preceded by a UTF-8
// byte-order mark) and reports it to sax. The streambuf is read in blocks of 64 KiB.
void parseJson(std::streambuf& in, nlohmann::json_sax<json>& sax);
void parseJson(std::string_view text, nlohmann::json_sax<json>& sax);

}  // namespace scaffold::core
